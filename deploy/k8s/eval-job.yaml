# Sharded evaluation: one pod per shard (an Indexed Job), each running the whole stack
# on its own DDS domain inside the pod and writing /results/shard-<index>/episodes.jsonl to
# a shared volume; then `fsnav-eval merge` (see deploy/README.md, which says how this file
# is tested: `completions` and the `/8` of --shard must agree).
apiVersion: batch/v1
kind: Job
metadata:
  name: fsnav-eval
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 16
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: eval
          image: fsnav:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              fsnav-eval run --set hm3d-like --arms full,greedy_frontier,always_deliberate,one_shot,no_semantic_grid,no_rescan,reactive_only
              --shard ${JOB_COMPLETION_INDEX}/8 --out /results/shard-${JOB_COMPLETION_INDEX}
          resources:
            requests: {cpu: "2", memory: 4Gi}
            limits: {cpu: "2", memory: 8Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: fsnav-results
