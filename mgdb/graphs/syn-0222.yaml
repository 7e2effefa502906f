id: syn-0222
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.19813436211209534, volume: 0.10542658583468875,
  height: 0.7639917695473248}
- {id: 1, label: LEG_B, length: 0.257150915487679, volume: 0.25609936418749074, height: 0.2577972709551656}
- {id: 2, label: BODY, length: 0.08133208015069675, volume: 0.20050273547242348, height: 0.6396604938271604}
- {id: 3, label: LEG_A, length: 0.24927467070807327, volume: 0.24057370989205973,
  height: 0.2577972709551656}
- {id: 4, label: HEAD_UPARM, length: 0.21410797154145556, volume: 0.1973976046133373,
  height: 0.9458968772694262}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
