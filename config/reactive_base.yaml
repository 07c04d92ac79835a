# reactive_base: the fast controller (DESIGN.md §4, docs/reactive_base.md). Every key is required.
map:
  resolution_m: 0.05          # 5 cm cells
  size_m: 60                  # each floor map is 60 m × 60 m, centred where the robot arrives on the floor
  depth_stride: 4             # mapping reads every 4th pixel (160×120 of 640×480)
  obstacle_min_height_m: 0.15 # points above the floor by more than this are obstacles ...
  obstacle_max_height_m: 1.6  # ... up to this height (the robot passes under higher geometry)
  agent_radius_m: 0.18        # the body: the sim's navigable mask keeps its centre this far from walls and furniture
  inflation_margin_m: 0.08    # the planner's costly band reaches agent_radius_m + this: one forward move's sideways
                              # drift at the turn threshold, 0.25 m x sin 0.31 (docs/reactive_base.md)
  mark_collisions: true       # a blocked forward move marks a segment just ahead an obstacle (what depth missed) ...
  collision_mark_half_width_m: 0.09  # ... this far to each side of the heading (half the radius: less than a door's clearance)
objects:
  cluster_tolerance_m: 0.4    # euclidean clustering of goal points into instances
  min_support: 2              # fused detections before an instance may authorize STOP ...
  min_detection_ratio: 0.25   # ... and detected in at least 1 in 4 of the frames that showed it clearly: within
                              # 3 m the detector finds a real object in most views (config/perception.yaml: recall
                              # 0.55-0.9 there for objects of 0.25 % of the image or more); it finds a look-alike
                              # (a confusion, 15 %) or an object a false detection fell on twice far less often
  evidence_range_m: 3.0       # views are counted within this range (beyond, misses are the detector's range)
  depth_band_m: 0.4           # box pixels within this of the median depth are the object ...
  min_point_height_m: 0.1     # ... unless they are this close to the floor: floor beside a bed is not the bed
  mask_erosion_px: 5          # with a segmenter mask, VLFM's object cloud: the mask eroded by 5 px (VLFM's
                              # object_map_erosion_size) ...
  mask_cluster_m: 0.2         # ... and only the largest cluster of its points at 0.2 m (VLFM's DBSCAN eps): what a
                              # boundary error or a leak lets in of an occluder or the background is dropped.
                              # Without a mask the box rule above applies.
  min_score: 0.3              # detections below this score are not candidates
frontiers:
  min_size_cells: 8           # 0.4 m of boundary
  value_radius_m: 0.5         # a frontier's value: mean of the value map within this radius
  switch_margin: 0.05         # hysteresis against flip-flopping between frontiers
  distance_weight_per_m: 0.01 # utility = value - 0.01 per metre: a value gap within the no-cue noise (1 SD, 0.03) is
                              # worth 3 m of travel, a real cue (0.1 over the no-cue level) 10 m (docs/reactive_base.md)
  cue_min_value: 0.18         # two noise SDs over the no-cue score 0.12: a lower value counts as 0.18, so frontiers
                              # without a cue rank by distance alone (0: off). On since session 19, with the distant-
                              # frontier model's no_preference (docs/reactive_base.md "Below the cue level")
  walk_distance: true         # a frontier's distance: the walk over the map (free cells, unknown ones at the planner's
                              # cost), not the straight line through walls; false: the straight line (docs/reactive_base.md
                              # "Frontiers are ranked by the walk")
  walk_block_m: 0.2           # ... measured on 20 cm blocks (4 x 4 cells): a sixteenth of the work of the map's cells
  match_radius_m: 1.0         # frontiers this close across steps are the same frontier
  reached_radius_m: 0.5
  stair_search_room: hallway  # the stair search (docs/reactive_base.md "Looking for stairs"): after a floor-stall window on
  stair_search_nearer_m: 10   # a floor with no frontier at the cue level and no floor known beyond the visited ones, a
                              # frontier views showed as a hallway (the room classifier's probability p) counts as 10 p m
                              # nearer: entering a room off the hall and coming back out is about twice its depth, 8-10 m
                              # for 4-5 m rooms. 0: off
  stair_search_past_cues_windows: 2  # after 2 floor-stall windows (160 steps) on a floor, a frontier at the cue level
                              # no longer holds the stair search off: decoy cues on a large floor kept it off until
                              # the step limit (docs/reactive_base.md "Looking for stairs"). 0: a cue always does
  searched_views: 3           # searched rooms (docs/reactive_base.md "Searched rooms"): a cell seen free within the
                              # detector's reliable range (objects.evidence_range_m, 3 m) in 3 frames with no goal
                              # candidate is searched (recall there 0.55-0.9 a view: missed thrice, 0.1-9 %),
                              # and a frontier's value is scaled by the unsearched share of the seen cells around it.
                              # 0: off
planner:
  inflated_cost: 8            # extra cost per cell inside the agent-radius band
  unknown_cost: 3             # extra cost per unknown cell
  replan_interval: 4          # replan at least every 4 steps
  lookahead_m: 0.5
  lookahead_max_m: 1.5        # aim at the farthest path point up to here that a straight line reaches as clear of walls
  turn_threshold_rad: 0.31    # turn when the heading error exceeds ~18° (0.6 × one 30° turn)
  search_margin_m: 2.0
behaviour:
  scan_turns: 12              # initial 360° scan of 30° turns
  success_distance_m: 1.0
  stop_distance_m: 0.9
  turn_rad: 0.5235987755982988
  forward_m: 0.25
  recovery_forward_steps: 3
  suppress_steps: 60          # tier-0: a stalled target stays suppressed this long
  suppress_radius_m: 1.0
  escalation_window: 30       # a second stall this soon after tier 0 escalates
triggers:
  contact_window: 6           # W
  contact_threshold: 3        # κ
  contact_cooldown: 15
  displacement_window: 20
  displacement_min_m: 0.3
  far_distance_m: 3.0         # d_far
  min_retrigger_steps: 15     # ≥ 15 steps between re-triggers of a loop
  floor_stall_window: 80       # a floor stalls when its last 80 steps (20 m of travel at most: more than crossing a
  floor_stall_min_gain_m2: 9.0 # house floor) uncovered less than 9 m², one small room (3 m x 3 m; the generator's
                               # rooms are 2.8-5 m wide): staying yields less than the opening scan of a new floor
  floor_stall_value_below: 0.18 # the value rule: a floor also stalls when, after that window on it, no frontier's value
                               # reaches this while a known floor has not been visited. The image-text score of a view
                               # with neither the goal, nor objects that co-occur with it, nor a room it belongs in is
                               # 0.12 +- 0.03 (config/perception.yaml image_text base, noise_sd): 0.18 is two SDs above.
                               # 0 turns it off (docs/reactive_base.md "When each floor rule fires").
  rescans_per_floor: 2
floors:                       # floors from the pose's z, never from the sim's floor index (docs/reactive_base.md "Floors")
  gap_m: 1.5                  # a level pose within 1.5 m of a known floor plane is on it; farther from all: a new floor.
                              # Half a storey: the most margin both against odometry drift on one floor and against
                              # a low storey (the sim's generator spaces floors 3.0 m; real storeys are 2.7-3.5 m)
  storey_height_m: 3.0        # labels: lround(z / 3.0) above the odometry origin (in the sim: the building's floor numbers)
  level_slope: 0.25           # a forward move rising or falling more than 0.25 m per m travelled is on a stair, not a
                              # floor (stairs rise 0.6-0.9 per m, the sim's ramps 1.0; floors and accessible ramps <= 0.125)
stairs:
  categories: [stairs]        # detection categories that mark a staircase
  direction_min_height_m: 0.12 # a seen stair with points 0.12 m above the floor (and none as far below) leads up,
                               # below (none above) down; all within 0.12 m of the floor: no direction yet, no landmark.
                               # A flight's first tread lies 0.15-0.2 m from the floor either way (docs/reactive_base.md)
  approach_radius_m: 0.6       # a stair seen without an axis: the climb starts this near its points
  # A seen stair's axis: the ramp fitted to its points (docs/reactive_base.md, "Stairs").
  foot_clearance_m: 0.5        # a stair up's entry: this far out from its foot, on level floor
  axis_min_points: 8           # voxels of its points, at least
  axis_max_residual_m: 0.25    # RMS of the points about the fitted ramp, at most
  axis_min_rise_m: 0.3         # z spread of the points, at least
  axis_max_edge_gap_m: 0.75    # the point nearest the floor's level: at most this far above or below it
  climb_max_steps: 40
  felt_min_travel_m: 0.005     # a blocked climb move that slid this far (5 mm, a fiftieth of a step) turns the climb along
                               # the slope it slid on, when steeper than floors.level_slope (docs/reactive_base.md)
  approach_max_steps: 120
  merge_radius_m: 1.0
gate:
  max_requests_per_step: 2
  crop_margin_px: 8
  # The verdict is kept per instance: its later detections are fused (accepted) or dropped
  # (rejected) without a call, until there is new evidence (docs/reactive_base.md).
  same_instance_radius_m: 0.5 # a detection whose centroid is this close to an asked instance's points is that instance
  reask_closer_m: 1.0         # new evidence: the robot is 1 m closer than when it last asked ...
  reask_bearing_rad: 0.785    # ... or sees the instance from 45° (or more) away from that view ...
  reask_extent_ratio: 2.0     # ... or the box covers 2x more (or less) of it, in m² at its distance (it came out from behind something)
  # A second look (docs/reactive_base.md): an accepted instance is re-asked as the robot walks up
  # to it, a vetoed one never was. A veto the model was unsure of is looked at once more, from closer.
  second_look_below: 0.8      # a veto with the model's confidence below this is unsure; 0: no second looks
  second_look_min_score: 0.6  # ... when the detector was confident of it (the two disagree); a spurious box scores lower
  second_look_within_m: 5.0   # pursued while the robot is this near the instance (the camera's depth range)
  second_look_closer_m: 0.5   # asked from this much nearer than the veto ...
  second_look_view_m: 1.0     # ... but not nearer than this: the crop shows the object whole
  second_look_max_steps: 30   # a look that takes longer (a detour, the detector missing it) is given up
memory:
  keyframe_translation_m: 0.75
  keyframe_rotation_rad: 0.785
  thumbnail_width: 160
  thumbnail_height: 120
  semantic_block: 8
  depth_stride: 8             # a keyframe carries every 8th depth pixel (80×60 of 640×480) for the memory's 3-D map;
                              # a camera too large for the IDL's 4800 values gets a wider stride
service:
  gate_timeout_ms: 500        # per step, for all gate verdicts; unanswered candidates fail open
  command_timeout_ms: 5000    # per trigger; the deliberator's own watchdog is longer in modelled time
  gate_timeout_fast_ms: 10000     # the same waits while the sim runs in fast mode (its clock says so): there
  command_timeout_fast_ms: 60000  # model latency is modelled time, these only guard against a hang
  frame_timeout_ms: 2000      # a step's image asked of the sim (its rgb_delivery: on_request): it answers from the
                              # frame it holds in well under a millisecond; this only guards against a hang
episode_log:
  dir: episodes               # per-episode logs for fsnav-map, written at episode end; relative: under the
                              # service's --log-dir (off without one); empty: off; --episode-log-dir DIR overrides
