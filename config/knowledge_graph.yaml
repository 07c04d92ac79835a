# The fixed category–room knowledge graph of the distant-frontier and floor loops
# (paper §Event-Triggered Deliberation: "the target's room affinities, read from a fixed
# category–room knowledge graph"). Read by the deliberator at start.
source: >-
  Hand-set commonsense priors P(category found | room type), in the spirit of the
  LLM/ConceptNet-derived co-occurrence priors of zero-shot ObjectNav work (ESC, L3MVN,
  VoroNav). Rounded to 0.05; estimated by us from how houses are usually furnished, NOT
  measured on HM3D/MP3D and NOT copied from the simulator's placement table
  (services/sim_bridge), so the agent does not read the sim's ground truth. Room names are
  the memory's room types (config/memory_store.yaml).
affinity:
  bed:        {bedroom: 0.95, living_room: 0.05, family_room: 0.05, other_room: 0.05}
  toilet:     {bathroom: 0.95, laundry_room: 0.05, utility_room: 0.05}
  sofa:       {living_room: 0.9, family_room: 0.8, tv_room: 0.75, lounge: 0.7, office: 0.15, bedroom: 0.1, porch: 0.1}
  tv_monitor: {living_room: 0.75, tv_room: 0.9, family_room: 0.6, bedroom: 0.3, office: 0.5, gym: 0.2, kitchen: 0.05}
  plant:      {living_room: 0.5, balcony: 0.6, porch: 0.5, dining_room: 0.35, entryway: 0.3, hallway: 0.25,
               office: 0.25, kitchen: 0.2, bedroom: 0.15, bathroom: 0.1}
  chair:      {dining_room: 0.95, office: 0.9, kitchen: 0.45, living_room: 0.55, bedroom: 0.3, family_room: 0.4,
               porch: 0.3, balcony: 0.3}
  table:      {dining_room: 0.95, kitchen: 0.45, office: 0.85, living_room: 0.65, family_room: 0.5, porch: 0.2}
  picture:    {living_room: 0.7, hallway: 0.45, bedroom: 0.6, dining_room: 0.5, entryway: 0.35, office: 0.35}
  cabinet:    {kitchen: 0.85, bathroom: 0.45, laundry_room: 0.5, garage: 0.45, office: 0.45, bedroom: 0.3,
               dining_room: 0.35, utility_room: 0.4}
  cushion:    {living_room: 0.8, family_room: 0.7, bedroom: 0.5, lounge: 0.6, tv_room: 0.6}
  chest_of_drawers: {bedroom: 0.65, closet: 0.3, hallway: 0.1}
  sink:       {bathroom: 0.9, kitchen: 0.85, laundry_room: 0.5, utility_room: 0.3}
  stool:      {kitchen: 0.35, bathroom: 0.1, garage: 0.2, office: 0.1}
  towel:      {bathroom: 0.85, laundry_room: 0.5, gym: 0.4, kitchen: 0.2}
  shower:     {bathroom: 0.65}
  bathtub:    {bathroom: 0.45}
  counter:    {kitchen: 0.9, bathroom: 0.35, laundry_room: 0.3}
  fireplace:  {living_room: 0.3, family_room: 0.25, lounge: 0.2}
  gym_equipment: {gym: 0.95, garage: 0.35, other_room: 0.1}
  seating:    {living_room: 0.3, hallway: 0.1, gym: 0.3, porch: 0.3, entryway: 0.2}
  clothes:    {bedroom: 0.45, closet: 0.8, laundry_room: 0.7}
