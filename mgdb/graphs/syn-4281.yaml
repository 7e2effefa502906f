id: syn-4281
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.17473387098882057, volume: 0.11946255154982041,
  height: 0.6757854821235103}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.10703892637656524, volume: 0.21005720367167754,
  height: 0.8930457746478874}
- {id: 2, label: BODY, length: 0.06976506741409107, volume: 0.11946255154982041, height: 0.670774647887324}
- {id: 3, label: LEG_B, length: 0.2678054140311909, volume: 0.23639749900226156, height: 0.29358372456964005}
- {id: 4, label: LEG_A, length: 0.2708785144718668, volume: 0.2403884528402288, height: 0.2834881630206772}
- {id: 5, label: ARM_A, length: 0.10977820671746535, volume: 0.0742317413861913, height: 0.7031134173461824}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
