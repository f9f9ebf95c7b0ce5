# owned by the filters/app helper
