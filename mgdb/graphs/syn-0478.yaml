id: syn-0478
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.19916367633875773, volume: 0.10690644307149162,
  height: 0.6596097965960979}
- {id: 1, label: BODY, length: 0.06401212989364599, volume: 0.1416593115622242, height: 0.6575342465753424}
- {id: 2, label: UNLABELED, length: 0.02107275671793725, volume: 0.009929390997352164,
  height: 0.7602739726027397}
- {id: 3, label: LEG_B, length: 0.2809089504068442, volume: 0.23543689320388353, height: 0.2757990867579908}
- {id: 4, label: HEAD_UPARM, length: 0.09958183816937889, volume: 0.17861871138570168,
  height: 0.8904109589041096}
- {id: 5, label: LOWARM_A, length: 0.07206879356673869, volume: 0.06685789938217124,
  height: 0.7203196347031963}
- {id: 6, label: LEG_A, length: 0.26319185490669716, volume: 0.2605913503971757, height: 0.30296272698311566}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
