id: syn-4247
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 300
nodes:
- {id: 0, label: BODY_LEGS, length: 0.14470082775939427, volume: 0.37362209830112825,
  height: 0.5888584474885844}
- {id: 1, label: BODY, length: 0.024531516617002164, volume: 0.03242121644404099,
  height: 0.7808219178082191}
- {id: 2, label: ARM_A, length: 0.19924250786806524, volume: 0.11269614835948646,
  height: 0.7649138311975254}
- {id: 3, label: ARM_B, length: 0.16433558608605423, volume: 0.08533264168071586,
  height: 0.8312133072407045}
- {id: 4, label: HEAD, length: 0.08056384095827417, volume: 0.10374789262093115, height: 0.904109589041096}
- {id: 5, label: LEG_A, length: 0.19637390064125457, volume: 0.14070807936713786,
  height: 0.19371800193718003}
- {id: 6, label: LEG_B, length: 0.19025182006995534, volume: 0.15147192322655947,
  height: 0.3212654924983693}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [5, 6]
