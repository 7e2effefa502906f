id: syn-2645
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16952958395493192, volume: 0.10510572460030942,
  height: 0.8094618055555555}
- {id: 1, label: LEG_B, length: 0.2262740055384163, volume: 0.25507993811242907, height: 0.24575407608695646}
- {id: 2, label: LOWBODY, length: 0.049059764221045465, volume: 0.04538421866941722,
  height: 0.5205965909090908}
- {id: 3, label: BODY, length: 0.05975160648942198, volume: 0.1306859205776173, height: 0.6021205357142858}
- {id: 4, label: HEAD, length: 0.07782688683331519, volume: 0.11562661165549253, height: 0.8663194444444445}
- {id: 5, label: LEG_A, length: 0.23478973114269422, volume: 0.24352759154203193,
  height: 0.24541440217391297}
- {id: 6, label: ARM_A, length: 0.18276842182017478, volume: 0.10458999484270241,
  height: 0.8088942307692307}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
