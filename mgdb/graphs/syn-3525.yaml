id: syn-3525
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17710667455992912, volume: 0.13649025069637882,
  height: 0.5742187500000001}
- {id: 1, label: LEG_B, length: 0.14531361715982324, volume: 0.0875208913649025, height: 0.1674107142857143}
- {id: 2, label: LEG_A, length: 0.0971033308166277, volume: 0.16440111420612813, height: 0.4135416666666666}
- {id: 3, label: BODY, length: 0.06206248717068942, volume: 0.11743732590529248, height: 0.5949519230769232}
- {id: 4, label: HEAD, length: 0.09626267516325936, volume: 0.13125348189415043, height: 0.8585526315789472}
- {id: 5, label: LEG_A, length: 0.2400526063749912, volume: 0.2598885793871866, height: 0.2503720238095237}
- {id: 6, label: ARM_A, length: 0.1820986087546799, volume: 0.103008356545961, height: 0.6794181034482758}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
