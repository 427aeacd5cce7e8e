# Exploration snapshots for `errt bench planning`: partly known maps of the paper cave
# (errt::CaveOptions::paperCave(seed), 27 x 27 x 4 m at 1 m) with the robot's start state.
#
# Each file is World::partiallyKnown(explored) written with OcTree::writeBinary: the first `explored`
# fraction of the free voxels reached by a 6-connected flood fill from the cave's start, plus the walls
# next to them; everything else is absent (unknown). tests/unit/bench/SnapshotDataTest.cpp regenerates
# them and checks they are byte-identical (ERRT_WRITE_TEST_DATA=1 rewrites them).
#
# Fields: name (as given to --snapshots), file (relative to this file), world and seed (how it was made),
# explored (fraction of the free space known), start (robot position X Y Z, at rest), bounds (planning
# bounds XMIN YMIN ZMIN XMAX YMAX ZMAX: the world's, not the known part's extent).
snapshots:
  - name: cave10
    file: cave1_known10.bt
    world: paper_cave
    seed: 1
    explored: 0.1
    start: [10.5, 17.5, 1.5]
    bounds: [0, 0, 0, 27, 27, 4]
  - name: cave30
    file: cave1_known30.bt
    world: paper_cave
    seed: 1
    explored: 0.3
    start: [10.5, 17.5, 1.5]
    bounds: [0, 0, 0, 27, 27, 4]
  - name: cave60
    file: cave1_known60.bt
    world: paper_cave
    seed: 1
    explored: 0.6
    start: [10.5, 17.5, 1.5]
    bounds: [0, 0, 0, 27, 27, 4]
