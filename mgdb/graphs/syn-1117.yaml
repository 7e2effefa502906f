id: syn-1117
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.08480823001735684, volume: 0.023458091723774385,
  height: 0.9377777777777777}
- {id: 1, label: ARM_B, length: 0.08605705011647911, volume: 0.08908803373748024,
  height: 0.8408888888888887}
- {id: 2, label: LOWARM_A, length: 0.08500902443335785, volume: 0.04410472676155334,
  height: 0.9766666666666666}
- {id: 3, label: LEG_B, length: 0.2128515166682577, volume: 0.2335266209804956, height: 0.40493827160493834}
- {id: 4, label: HEAD, length: 0.08005802254818985, volume: 0.09031804603760325, height: 0.8733333333333334}
- {id: 5, label: BODY, length: 0.06687319655683388, volume: 0.16095589527323848, height: 0.6593650793650793}
- {id: 6, label: UNLABELED, length: 0.013589501022009568, volume: 0.0059743454577402925,
  height: 0.7599999999999999}
- {id: 7, label: LEG_A, length: 0.23306620811598774, volume: 0.25144965735371644,
  height: 0.26824691358024677}
- {id: 8, label: ARM_A, length: 0.13768725052152755, volume: 0.10112458267439818,
  height: 0.8225641025641027}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
