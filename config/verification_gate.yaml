# verification_gate (docs/slow_layer.md).
proxy_address: 127.0.0.1:50051   # vlm_proxy's listen address (config/vlm_proxy.yaml)
call_timeout_s: 20               # one verify call; past it the candidate is accepted (fail open)
cap_per_episode: 40              # the gate's own cap; the proxy's gate cap (60 per run) bounds it again
reject_min_confidence: 0.6       # a "no" below this confidence does not veto: false negatives cost
                                 # more than false positives (a vetoed goal may not be seen again)
prompt: >-
  The image is a crop of a robot's camera frame around an object that a detector labelled
  "{{category}}". Is the object in the crop really a {{category}}? Judge the object in
  the centre of the crop, not the background. Reply exactly as
  {"is_target": true or false, "confidence": <number between 0 and 1>}.
