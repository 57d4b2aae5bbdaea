# `setplay eval` shards as a Kubernetes Indexed Job (docs/cluster.md).
# Pod K of the 4 completions runs the trials i with i % 4 == K and writes
# /eval/out/part-K.json on the shared volume; eval-merge-job.yaml, applied once this Job
# is complete, sums the parts into the single run's result:
#
#   kubectl apply -f tools/deploy/k8s/eval-job.yaml
#   kubectl wait --for=condition=complete --timeout=1h job/setplay-eval-shards
#   kubectl apply -f tools/deploy/k8s/eval-merge-job.yaml
#
# The image must hold the setplay program (PATH) and the setplays to evaluate (under
# /eval/plays here, or put them on the volume). SHARDS must equal `completions`;
# `parallelism` is how many pods run at once. The volume needs ReadWriteMany (NFS, CephFS,
# a cloud file store) because the pods may land on different nodes.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: setplay-eval
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 1Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: setplay-eval-shards
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 4            # a pod that fails is retried with the same index
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: eval
          image: registry.example.org/setplay:latest
          env:
            # JOB_COMPLETION_INDEX (0..completions-1) is set by the Job controller.
            - name: SHARDS
              value: "4"
            - name: PLAY
              value: /eval/plays/thesis_corner.setplay
            - name: SCENARIO
              value: /eval/plays/thesis_corner.scenario.json
            - name: TRIALS
              value: "100000"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              mkdir -p /eval/out &&
              exec setplay eval "$PLAY" --scenario "$SCENARIO" --trials "$TRIALS"
              --jobs 1 --shard "$JOB_COMPLETION_INDEX/$SHARDS"
              --format json -o "/eval/out/part-$JOB_COMPLETION_INDEX.json"
          resources:
            requests:
              cpu: "1"
              memory: 128Mi
            limits:
              cpu: "1"
              memory: 512Mi
          volumeMounts:
            - name: out
              mountPath: /eval/out
      volumes:
        - name: out
          persistentVolumeClaim:
            claimName: setplay-eval
