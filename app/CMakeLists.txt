# penumbra applications: batch (the contract command); desktop/ will follow.
add_subdirectory(study)
add_subdirectory(batch)
add_subdirectory(render)
add_subdirectory(gui)
