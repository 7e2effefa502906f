id: syn-1168
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.08342953060717927, volume: 0.0247411826636252, height: 0.9368888888888889}
- {id: 1, label: ARM_B, length: 0.0825123853988504, volume: 0.08896297596069487, height: 0.8408888888888887}
- {id: 2, label: LOWARM_A, length: 0.09150560905638813, volume: 0.05448324267415337,
  height: 0.9777777777777779}
- {id: 3, label: LEG_B, length: 0.2040842249680829, volume: 0.23188278645376384, height: 0.40493827160493834}
- {id: 4, label: HEAD, length: 0.07544418362451004, volume: 0.08027724162133709, height: 0.8733333333333334}
- {id: 5, label: BODY, length: 0.06411870915493922, volume: 0.16072995262326725, height: 0.6593650793650793}
- {id: 6, label: UNLABELED, length: 0.01302975345062875, volume: 0.005965958940164942,
  height: 0.7599999999999999}
- {id: 7, label: LEG_A, length: 0.22346627918904843, volume: 0.2511844183190034, height: 0.26824691358024677}
- {id: 8, label: ARM_A, length: 0.16240932455037285, volume: 0.10177224074399019,
  height: 0.8029166666666666}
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
