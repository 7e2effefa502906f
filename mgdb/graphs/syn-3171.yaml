id: syn-3171
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10878344942106062, volume: 0.08015805814281685,
  height: 0.6233333333333333}
- {id: 1, label: LEG_B, length: 0.24975882919929268, volume: 0.2622071690657635, height: 0.2451770451770452}
- {id: 2, label: ARM_A, length: 0.02089876274580051, volume: 0.03485746542478126,
  height: 0.6987179487179487}
- {id: 3, label: BODY, length: 0.058216296407627426, volume: 0.11762630539091168,
  height: 0.5764957264957264}
- {id: 4, label: HEAD_UPARM, length: 0.09441977117182278, volume: 0.1429579452441434,
  height: 0.8686609686609685}
- {id: 5, label: LEG_A, length: 0.2627274770203554, volume: 0.2627011007620661, height: 0.24347319347319335}
- {id: 6, label: ARM_A, length: 0.20519541403404062, volume: 0.09949195596951738,
  height: 0.5865201465201465}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
