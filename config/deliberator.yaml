# deliberator (docs/slow_layer.md). Relative paths resolve against this file's folder.
proxy_address: 127.0.0.1:50051     # vlm_proxy's listen address (config/vlm_proxy.yaml)
skills_dir: ../skills              # skills/<name>.md; edits are picked up without a restart
knowledge_graph: knowledge_graph.yaml
reload_check_s: 1.0                # how often skill files' mtimes are checked
call_timeout_s: 60                 # one model call; the skill's wall_clock_s bounds the decision
memory_timeout_s: 2.0              # one memory query (the memory answers in milliseconds)
retrigger_min_steps: 15            # paper appendix: >= 15 steps between re-triggers of a loop

recovery:
  same_stall_steps: 60      # a repeat stall trigger within this many steps ...
  same_stall_radius_m: 1.0  # ... and this far from the first continues the same stall (next round)
  forward_steps: 4          # 1 m of MOVE_FORWARD after turning: enough to clear a chair leg
  turn_deg: 30              # the sim's TURN_LEFT / TURN_RIGHT
  disable_radius_m: 1.0     # region disabled when every round failed

frontier:
  max_candidates: 4         # nearest far frontiers offered (A-D): more dilutes the text round
  validity_steps: 80        # ~20 m of travel at 0.25 m/step, more than a far frontier needs
  one_shot_max_images: 4    # one_shot ablation: all candidates' views in one call
  retrieve_items: 8
  objects_per_candidate: 5
  text_commit_needs_view: true  # a commitment from the text round alone is looked at (its view and the next
                                # candidate's) before it is followed; false: the paper's loop follows it

rescan:
  per_floor: 2              # paper appendix: rescan <= 2 per floor
  montage_tiles: 8          # paper appendix: montage of <= 8 keyframes
  validity_steps: 100
