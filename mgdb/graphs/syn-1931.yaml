id: syn-1931
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.24867867527080317, volume: 0.26110460401838004,
  height: 0.24726775956284155}
- {id: 1, label: ARM_A, length: 0.10958318567300675, volume: 0.09658527795296874,
  height: 0.6338797814207651}
- {id: 2, label: LOWBODY, length: 0.07209904098004628, volume: 0.1283899450400937,
  height: 0.58932324506095}
- {id: 3, label: UNLABELED, length: 0.013280667980312367, volume: 0.005676187043877828,
  height: 0.7049180327868853}
- {id: 4, label: HEAD_UPARM, length: 0.0973264074616693, volume: 0.15776196053698532,
  height: 0.8606557377049181}
- {id: 5, label: LEG_A, length: 0.24900286983691655, volume: 0.2573204793224615, height: 0.2472027062190997}
- {id: 6, label: BODY, length: 0.026108808172866337, volume: 0.028921524461663215,
  height: 0.7409836065573772}
- {id: 7, label: ARM_A, length: 0.13685068126018782, volume: 0.0441481214523831, height: 0.8012295081967213}
- {id: 8, label: ARM_B, length: 0.04706966336419141, volume: 0.020091900171186592,
  height: 0.8278688524590164}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
