id: syn-4056
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1950
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1950
nodes:
- {id: 0, label: ARM_B, length: 0.19501131534928523, volume: 0.1072579605517597, height: 0.8361904761904759}
- {id: 1, label: HEAD, length: 0.09460519160889452, volume: 0.13136521851231148, height: 0.8152380952380953}
- {id: 2, label: LEG_B, length: 0.2241918948380781, volume: 0.17390743844269693, height: 0.2385034013605442}
- {id: 3, label: BODY, length: 0.11720826868731372, volume: 0.28477504189764086, height: 0.5931216931216932}
- {id: 4, label: ARM_A, length: 0.14935200657080125, volume: 0.11615315199174939,
  height: 0.8204968944099378}
- {id: 5, label: LEG_A, length: 0.21963132294562712, volume: 0.1865411886038417, height: 0.2589635854341737}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
