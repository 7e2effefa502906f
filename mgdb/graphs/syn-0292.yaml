id: syn-0292
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: LEG_B, length: 0.22734691184136427, volume: 0.2428615766604593, height: 0.4024835646457269}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.27586128814303756, volume: 0.22905027932960892,
  height: 0.8989424206815511}
- {id: 2, label: LEG_A, length: 0.2625343969654455, volume: 0.2439478584729981, height: 0.2652761457109282}
- {id: 3, label: BODY, length: 0.08459795953986865, volume: 0.19040968342644318, height: 0.6697635135135135}
- {id: 4, label: ARM_A, length: 0.14965944351028407, volume: 0.09373060211049038,
  height: 0.6925675675675677}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
