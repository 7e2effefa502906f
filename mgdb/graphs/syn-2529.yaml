id: syn-2529
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.18544459161165386, volume: 0.1151524185734516, height: 0.7584084084084084}
- {id: 1, label: BODY, length: 0.07867063929424573, volume: 0.18841767906387422, height: 0.6829954954954954}
- {id: 2, label: LEG_B, length: 0.2566421841960824, volume: 0.2350749049713051, height: 0.2905405405405405}
- {id: 3, label: HEAD_UPARM, length: 0.2207483057950639, volume: 0.22568383394201388,
  height: 0.9471544715447155}
- {id: 4, label: LEG_A, length: 0.258494279102954, volume: 0.23567116344935532, height: 0.2745830937320298}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
