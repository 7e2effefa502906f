id: syn-4360
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_B, length: 0.15283549394682125, volume: 0.09670079635949945,
  height: 0.7137681159420289}
- {id: 1, label: LEG_B, length: 0.19675182985774695, volume: 0.1231197067374542, height: 0.19377289377289378}
- {id: 2, label: HEAD, length: 0.09145610200219394, volume: 0.11831626848691698, height: 0.9089743589743587}
- {id: 3, label: BODY_LEGS, length: 0.17514921382225782, volume: 0.43129819239034267,
  height: 0.5967948717948718}
- {id: 4, label: LEG_A, length: 0.19824093207696425, volume: 0.11958033118442676,
  height: 0.19450549450549456}
- {id: 5, label: ARM_A, length: 0.18556642829401587, volume: 0.11098470484136017,
  height: 0.703525641025641}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
