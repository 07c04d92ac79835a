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
