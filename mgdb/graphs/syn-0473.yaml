id: syn-0473
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.14700944867795365, volume: 0.10954885696945174,
  height: 0.7129514321295143}
- {id: 1, label: LOWARM_A, length: 0.037204459020409385, volume: 0.020028322880841592,
  height: 0.5707762557077626}
- {id: 2, label: LOWARM_B, length: 0.02969680612148803, volume: 0.026603277361925956,
  height: 0.5667808219178082}
- {id: 3, label: LEG_B, length: 0.2715932458751802, volume: 0.17661339267651224, height: 0.2685909980430528}
- {id: 4, label: HEAD_UPARM, length: 0.09744116240145138, volume: 0.16912805988266233,
  height: 0.904109589041096}
- {id: 5, label: BODY_ARM, length: 0.11500765759843776, volume: 0.2640097107020028,
  height: 0.6974214343271555}
- {id: 6, label: LEG_A, length: 0.3020472203050797, volume: 0.23406837952660328, height: 0.2819115815691157}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
