id: syn-1490
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19453401897157058, volume: 0.14968068121341138,
  height: 0.7195027195027194}
- {id: 1, label: LEG_B, length: 0.23193202492192003, volume: 0.2013038850452368, height: 0.2411858974358974}
- {id: 2, label: LOWBODY, length: 0.019642394088644467, volume: 0.018094731240021287,
  height: 0.5576923076923077}
- {id: 3, label: BODY, length: 0.07602137120872227, volume: 0.18147951037786056, height: 0.6802413273001509}
- {id: 4, label: LOWBODY, length: 0.017858338524787486, volume: 0.016764236295902075,
  height: 0.564102564102564}
- {id: 5, label: HEAD, length: 0.07976972931982988, volume: 0.10564129856306545, height: 0.9030448717948717}
- {id: 6, label: ARM_A, length: 0.19001205544331065, volume: 0.13770622671633845,
  height: 0.7214452214452214}
- {id: 7, label: LEG_A, length: 0.19023006752121463, volume: 0.1893294305481639, height: 0.46086369770580293}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
