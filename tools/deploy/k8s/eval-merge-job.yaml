# Sums the parts of eval-job.yaml into /eval/out/result.json (docs/cluster.md). Apply it
# after `kubectl wait --for=condition=complete job/setplay-eval-shards`; Kubernetes has no
# dependency between Jobs. `setplay eval merge` refuses a missing or doubled shard.
# Read the result with a pod that mounts the claim, e.g.
#   kubectl logs job/setplay-eval-merge     (it prints the table form after the JSON)
apiVersion: batch/v1
kind: Job
metadata:
  name: setplay-eval-merge
spec:
  completions: 1
  backoffLimit: 1
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.org/setplay:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              setplay eval merge /eval/out/part-*.json --format json -o /eval/out/result.json &&
              setplay eval merge /eval/out/part-*.json --format table
          volumeMounts:
            - name: out
              mountPath: /eval/out
      volumes:
        - name: out
          persistentVolumeClaim:
            claimName: setplay-eval
