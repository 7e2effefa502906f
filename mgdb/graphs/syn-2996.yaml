id: syn-2996
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.016675993245806497, volume: 0.0009004952723998199,
  height: 0.5030487804878049}
- {id: 1, label: UNLABELED, length: 0.027463469391205957, volume: 0.0028515683625994297,
  height: 0.475609756097561}
- {id: 2, label: ARM_A, length: 0.15831477579913164, volume: 0.10820951523337835,
  height: 0.6837136113296618}
- {id: 3, label: BODY, length: 0.02236386399163442, volume: 0.012832057631697433,
  height: 0.7560975609756098}
- {id: 4, label: HEAD_UPARM, length: 0.11309763973743517, volume: 0.18077442593426385,
  height: 0.8908246225319397}
- {id: 5, label: LOWBODY, length: 0.060114683401998784, volume: 0.12441843013657511,
  height: 0.6579111944965603}
- {id: 6, label: LEG_B, length: 0.26211960359728526, volume: 0.2513882635449497, height: 0.2756910569105691}
- {id: 7, label: LOWARM_A, length: 0.0751354559246783, volume: 0.064985742158187,
  height: 0.7162601626016261}
- {id: 8, label: LEG_A, length: 0.264714514910824, volume: 0.2536395017259493, height: 0.28380620540899293}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
