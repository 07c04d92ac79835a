# sim_bridge: the lock-step simulator (docs/sim.md).
mode: fast            # fast: sim time advances by modelled time; real_time: that time is slept
actuation_s: 0.25     # time one discrete action takes on the robot (added to sim time every step)
camera:
  width: 640          # HM3D/MP3D ObjectNav challenge resolution is 640x480
  height: 480
  hfov_deg: 79        # the ObjectNav challenge camera
  min_depth_m: 0.5
  max_depth_m: 5.0
  height_m: 0.88
rgb_encoding: jpeg    # jpeg | raw
rgb_delivery: on_request  # every_step | on_request: the colour image only when the base asks for the step's
                          # (a keyframe or a gate crop, about one step in four) over fsnav/sensors/frame_request,
                          # the same pixels as every_step sends. every_step: in every observation, for recordings
                          # and viewers that want every frame (docs/sim.md "Images on request")
jpeg_quality: 80
cache_dir: cache/sets  # where fsnav-eval generates the built-in sets: EpisodeSpec.building may name one of their buildings
republish_s: 1.0      # re-send the current step when no action came for this long (late subscribers)
