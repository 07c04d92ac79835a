# vlm_proxy (docs/vlm_proxy.md). Relative paths resolve against this file's folder.
listen: 127.0.0.1:50051            # loopback only unless you mean otherwise
admin_token_file: vlm_admin.token  # created with a random token on first start (keep it out of git)
backend: sim                       # sim | openai | replay; switch live with fsnav-ctl set-backend or SIGHUP

# Per run (one episode): the paper's Table 3 / §Arbitration and Budget Control.
# Fixed for the life of the process: neither SetBackend nor reload can lift them.
budgets:
  deliberation_calls: 20         # model calls of all deliberative loops together
  deliberation_image_calls: 10   # of which image-bearing
  gate_calls: 60                 # the verification gate's own cap (about one per confirmed detection)
  floor_calls: 4                 # the floor decision's own cap (single text call each time a floor stalls)
  decision_limit_s: 180          # a decision over this disables model calls for the rest of the run
  max_tracked_runs: 4096         # counters of older runs are forgotten

breaker:
  failure_threshold: 3   # consecutive failures (timeouts included) that open it
  cooldown_s: 30         # then one half-open probe

latency_buckets_s: [0.5, 1, 2, 4, 8, 16, 32, 64, 128]
default_deadline_s: 120   # for a client that sends no gRPC deadline
record_path: ""           # a JSONL file to record every answered call (the replay backend reads it)

backends:
  sim:
    config_file: vlm_sim.yaml
  openai:
    base_url: http://127.0.0.1:8000/v1   # vLLM; Ollama: http://127.0.0.1:11434/v1; llama.cpp: :8080/v1
    model: Qwen/Qwen2.5-VL-7B-Instruct
    api_key_env: ""            # name of an environment variable holding the key, or
    api_key_file: ""           # a file holding it (never logged)
    request_timeout_s: 60      # per attempt; vLLM queues without limit, only this protects us
    connect_timeout_s: 2
    retry_after_cap_s: 5       # a longer Retry-After fails the call instead of waiting
    max_attempts: 2            # on 429 / 503
    temperature: 0.0
    max_tokens: 256
    json_schema: true          # response_format json_schema (vLLM, llama.cpp, Ollama ≥ 0.5)
  replay:
    log: vlm_replay.jsonl
