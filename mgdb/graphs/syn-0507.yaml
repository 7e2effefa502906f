id: syn-0507
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17830350848460977, volume: 0.10796401199600135,
  height: 0.8468013468013468}
- {id: 1, label: LEG_B, length: 0.2362638177970975, volume: 0.2208152837942908, height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.08055896224225921, volume: 0.20670887481950462, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.08317938223351547, volume: 0.1208486060202155, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.24339082075790833, volume: 0.2358102854604021, height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.17830350848460977, volume: 0.10785293790958571,
  height: 0.8468013468013468}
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
