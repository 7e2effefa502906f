id: syn-3856
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 540
nodes:
- {id: 0, label: LEG_B, length: 0.24606715942141663, volume: 0.2454967248908297, height: 0.323076923076923}
- {id: 1, label: LEG_A, length: 0.23870914602973978, volume: 0.2494541484716157, height: 0.3413237924865833}
- {id: 2, label: BODY, length: 0.07228303232248905, volume: 0.18490720524017468, height: 0.722144522144522}
- {id: 3, label: ARM_A, length: 0.17282004324213388, volume: 0.10903384279475982,
  height: 0.6960552268244575}
- {id: 4, label: ARM_B, length: 0.18327022066416454, volume: 0.09047489082969432,
  height: 0.7505376344086022}
- {id: 5, label: HEAD, length: 0.08685039832005605, volume: 0.12063318777292577, height: 0.9047619047619048}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
