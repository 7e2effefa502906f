id: syn-0159
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1758766279989376, volume: 0.10048520895288779, height: 0.7989864864864865}
- {id: 1, label: LEG_B, length: 0.2497674975646903, volume: 0.24980435122867428, height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.07943770924924702, volume: 0.2083268117076225, height: 0.6764705882352942}
- {id: 3, label: HEAD, length: 0.07506916267172867, volume: 0.10674596963531069, height: 0.9045045045045047}
- {id: 4, label: LEG_A, length: 0.25019130757538316, volume: 0.2377523869150102, height: 0.2596319723979298}
- {id: 5, label: ARM_A, length: 0.16965769494001318, volume: 0.0968852715604946, height: 0.8012205754141236}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
