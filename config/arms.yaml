# fsnav-eval arms: each a set of the ablation switches of DESIGN.md §4 (the Full system is
# the first value of each switch). Table 2 of the paper lists the first six; reactive_only
# is the base alone, the floor every failure path lands on.
arms:
  full:
    label: "Ours (Full)"
    frontier_choice: deliberate_far
    evidence: adaptive
    semantic_grid: true
    rescan: true
    slow_layer: true
  greedy_frontier:
    label: "Greedy Frontier"
    frontier_choice: argmax
    evidence: adaptive
    semantic_grid: true
    rescan: true
    slow_layer: true
  always_deliberate:
    label: "Always-Deliberate"
    frontier_choice: deliberate_all
    evidence: adaptive
    semantic_grid: true
    rescan: true
    slow_layer: true
  one_shot:
    label: "One-Shot"
    frontier_choice: deliberate_far
    evidence: one_shot
    semantic_grid: true
    rescan: true
    slow_layer: true
  no_semantic_grid:
    label: "w/o Semantic Grid"
    frontier_choice: deliberate_far
    evidence: adaptive
    semantic_grid: false
    rescan: true
    slow_layer: true
  no_rescan:
    label: "w/o Rescan"
    frontier_choice: deliberate_far
    evidence: adaptive
    semantic_grid: true
    rescan: false
    slow_layer: true
  reactive_only:
    label: "Reactive base only"
    frontier_choice: argmax
    evidence: adaptive
    semantic_grid: true
    rescan: false
    slow_layer: false
  no_occlusion_check:
    label: "w/o Occlusion Check"
    frontier_choice: deliberate_far
    evidence: adaptive
    semantic_grid: true
    rescan: true
    slow_layer: true
    occlusion_check: false    # memory recall ignores its 3-D map (optional key, default true; issue 18)
# What `fsnav-eval run` uses without --arms.
default: [full, greedy_frontier, always_deliberate, one_shot, no_semantic_grid, no_rescan, reactive_only]
