# memory_store: the coordinate-anchored memory (DESIGN.md §4; paper "Coordinate-Anchored Memory").
# Every capacity below bounds memory use; docs/memory.md states the resulting bound.
grid:
  coarsening: 8                 # semantic cell = 8×8 occupancy cells: 0.4 m at 5 cm (Π = ⌊Π_px/8⌋)
  max_occupancy_cells: 4096     # footprint row/col must be in [0, 4096): 204.8 m at 5 cm
  max_footprint_cells: 40000    # one view (79°, 5 m) covers ~7 000 cells; more is a broken writer
  keyframe_ring: 8              # keyframe ids kept per semantic cell (newest replace oldest)
  instances_per_cell: 8         # object instances anchored in one 0.4 m cell
  supports_per_instance: 6      # supporting keyframe ids kept per instance
  confirm_sightings: 2          # the paper's "observed at least twice"
  instance_merge_radius_m: 0.6  # same class closer than this is the same instance
keyframes:
  max_floors: 8                 # floors 0..7 (MemoryReply carries at most 8 floor summaries)
  per_floor_capacity: 500       # 500 steps of one floor at one keyframe a step; oldest evicted first
  max_jpeg_bytes: 32768         # a 160×120 thumbnail is ~4-8 KiB
  max_width: 320
  max_height: 240
retrieval:
  lambda_per_m: 0.1             # λ of s(k) = cos(Δβ) − λ·d: 1 m of distance costs what 25° of bearing does
  min_distance_m: 0.5           # distance band = the depth sensor's range (0.5-5 m)
  max_distance_m: 5.0
  relaxed_radius_cells: 2       # relaxed footprint: semantic cells within 2 (0.8 m) of the query cell
  instance_radius_m: 3.0
  coverage_radius_m: 2.0
  room_radius_m: 1.2
  default_keyframes: 4
  context_lines: 8
  wait_for_writes_s: 0.5        # a query of step k waits at most this long for the base's writes of step k
  occlusion_check: true         # a candidate view must see the point through the 3-D map (false: the ablation)
  occlusion_tolerance_m: 0.3    # ... the ray's last 0.3 m may be occupied: the target's own surface
  target_height_m: 0.5          # ... the point is 0.5 m above the keyframe's floor (queries are 2-D)
map3d:
  resolution_m: 0.2             # OcTree voxel edge: 1.3 ms CPU per keyframe (0.1 m: 9 ms; bench_map3d, docs/memory.md)
  max_range_m: 5.0              # ray-cast insertion up to the depth sensor's range; longer rays mark free space only
  max_depth_m: 10.0             # a keyframe depth value above 10 m is malformed (0 = no return)
  max_depth_width: 80           # a keyframe's depth is at most 80×60 (the IDL holds 4800 values)
  max_depth_height: 60
  min_stair_opening_m2: 0.2     # a patch seen free through a floor's plane is a stair opening from 0.2 m² (5 voxels)
episode_log:
  dir: episodes                 # each episode's 3-D map as <dir>/<episode>/map3d.bt, beside the reactive base's log of it
                                # (the same key there); relative: under --log-dir (off without one); empty: off
montage:
  max_tiles: 8                  # the rescan loop's montage of ≤ 8 keyframes
  tile_width: 160
  tile_height: 120
  jpeg_quality: 85
categories:
  # HM3D's six, MP3D's 21 and the context classes the simulated detector reports.
  objects: [chair, bed, plant, toilet, tv_monitor, sofa, table, picture, cabinet, cushion, chest_of_drawers,
            sink, stool, towel, shower, bathtub, counter, fireplace, gym_equipment, seating, clothes,
            oven, refrigerator, dining_table, microwave, book, clock, vase, cup, bottle, lamp, desk,
            bookshelf, washing_machine, door, window, mirror, bench, shelf, wardrobe, dresser, nightstand,
            pillow, clutter, stairs]
  rooms: [bedroom, bathroom, kitchen, living_room, dining_room, hallway, office, laundry, laundry_room, closet,
          garage, stairs, entryway, family_room, utility_room, tv_room, gym, porch, balcony, lounge, other_room]
