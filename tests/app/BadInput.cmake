# Malformed inputs through penumbra-batch (issue 8, item 3; contract §1 "Bad
# input"): each exits non-zero with one `error:` line naming the file, the
# object or light, the polygon (index and PolygonId) or row, and the reason,
# and leaves the working folder empty: no output folder, no result file, no
# temporary. The inputs are written by data/bad/make_bad_inputs.py.
set(PENUMBRA_BAD ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
set(PENUMBRA_BAD_POINTS ${PENUMBRA_BAD}/valid.points.csv)

# penumbra_bad_input(<name> run|sensor-grid|probe <stderr regex> [file])
#   the scene file is data/bad/<file or name>.scene.json; the regex is matched
#   after "error: <scene path>: ".
function(penumbra_bad_input name command reason)
  set(file ${name})
  if(ARGC GREATER 3)
    set(file ${ARGV3})
  endif()
  set(scene ${PENUMBRA_BAD}/${file}.scene.json)
  if(command STREQUAL "run")
    set(args run ${scene} --out out)
  elseif(command STREQUAL "sensor-grid")
    set(args sensor-grid ${scene} --out grid)
  else()
    set(args probe ${scene} --frame 0 --points ${PENUMBRA_BAD_POINTS} --out result.csv)
  endif()
  penumbra_batch_test(NAME bad-input.${name}.${command} EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
    STDERR_REGEX "error: [^\n]*/bad/${file}\\.scene\\.json: ${reason}"
    ARGS ${args})
endfunction()

set(box1 "object 'box' polygon 1 \\(PolygonId 2\\): ")
set(panel "light 'panel' \\(light 0\\): ")

# The file and its JSON.
penumbra_bad_input(malformed-json run "malformed JSON.*line 2, column 15")
penumbra_bad_input(number-overflow sensor-grid "malformed JSON.*'1e999'.*not finite")
penumbra_bad_input(top-level-array probe "the scene must be a JSON object")
penumbra_bad_input(wrong-format run "unsupported format 'penumbra-scene/2'")
penumbra_bad_input(no-lights sensor-grid "the scene has no 'lights'")
penumbra_bad_input(empty-objects probe "'objects' is empty")
penumbra_batch_test(NAME bad-input.missing-scene.run EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "error: [^\n]*/bad/absent\\.scene\\.json: scene file not found"
  ARGS run ${PENUMBRA_BAD}/absent.scene.json --out out)

# Lights.
penumbra_bad_input(radiance-negative run "${panel}'radiance' must be finite and positive, not -2.5")
penumbra_bad_input(light-non-convex sensor-grid "${panel}not convex")
penumbra_bad_input(light-non-planar probe "${panel}not planar")

# Objects, meshes, transforms and poses.
penumbra_bad_input(polygons-and-mesh run "object 'box': .*both 'polygons' and 'mesh'")
penumbra_bad_input(mesh-missing sensor-grid "object 'desk': mesh file '[^']*/bad/meshes/absent\\.obj' not found")
penumbra_bad_input(mesh-degenerate-polygon run "object 'desk' polygon 1 \\(PolygonId 2\\): degenerate")
penumbra_bad_input(mesh-garbage probe "object 'desk': [^\n]*garbage\\.ply")
penumbra_bad_input(poses-on-static run "object 'box': .*has 'poses' but is static")
penumbra_bad_input(dynamic-without-poses probe "object 'box': .*is dynamic but has no 'poses'")
penumbra_bad_input(scale-negative sensor-grid "object 'box' transform: .*'scale' must be positive, not -1")
penumbra_bad_input(rotate-zero-axis run "object 'box' transform: .*'axis' is the zero vector")
penumbra_bad_input(pose-not-an-object run "object 'box' pose 0: .*must be a JSON object")

# Polygons: each names object 'box', its polygon 1 and PolygonId 2.
penumbra_bad_input(vertex-two-numbers run "${box1}vertex 1 must be an array of 3 numbers")
penumbra_bad_input(null-coordinate sensor-grid "${box1}vertex 1 must be an array of 3 numbers, but element 2 is a null")
penumbra_bad_input(too-few-vertices probe "${box1}too few vertices: 2")
penumbra_bad_input(repeated-vertex run "${box1}repeated vertex: vertices 1 and 2")
penumbra_bad_input(degenerate-area sensor-grid "${box1}degenerate: area")
penumbra_bad_input(degenerate-area run "${box1}degenerate: area")
penumbra_bad_input(non-planar probe "${box1}not planar: vertex")
penumbra_bad_input(non-planar run "${box1}not planar: vertex")
penumbra_bad_input(self-intersecting run "${box1}self-intersecting: edges 0 and 2")
penumbra_bad_input(self-intersecting sensor-grid "${box1}self-intersecting: edges 0 and 2")
penumbra_bad_input(non-planar-at-pose run "${box1}at pose 1: not planar")

# Points files (probe on the valid scene): each names the points file and its row.
function(penumbra_bad_points name reason)
  penumbra_batch_test(NAME bad-input.points-${name}.probe EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
    STDERR_REGEX "error: [^\n]*/bad/${name}\\.points\\.csv: ${reason}"
    ARGS probe ${PENUMBRA_BAD}/valid.scene.json --frame 0 --points ${PENUMBRA_BAD}/${name}.points.csv
         --out result.csv)
endfunction()
penumbra_bad_points(bad-header "bad header 'x,y,z,polygon'")
penumbra_bad_points(nan-row2 "row 2: y 'nan' is not")
penumbra_bad_points(polygon-out-of-range-row1 "row 1: polygon_id 7 is out of range")
penumbra_bad_points(off-polygon-row2 "row 2: ")
penumbra_bad_points(columns-row3 "row 3: expected 4 columns")
penumbra_bad_points(empty "empty file")
penumbra_bad_points(absent "points file not found")

# Into an existing folder (the working folder itself): the staging folder made
# inside it is gone after the refusal.
penumbra_batch_test(NAME bad-input.into-existing-folder.run EXPECT_EXIT nonzero ONE_ERROR_LINE ONLY_FILES
  STDERR_REGEX "error: [^\n]*/bad/non-planar\\.scene\\.json: ${box1}not planar"
  ARGS run ${PENUMBRA_BAD}/non-planar.scene.json --out .)
