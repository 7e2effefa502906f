id: syn-4364
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 810
nodes:
- {id: 0, label: ARM_B, length: 0.16365009541724154, volume: 0.08073094231555979,
  height: 0.8229112833763997}
- {id: 1, label: UNLABELED, length: 0.028172034261931243, volume: 0.0006818491749624983,
  height: 0.9843023255813953}
- {id: 2, label: ARM_A, length: 0.17525119131375233, volume: 0.10350470475930723,
  height: 0.7165374677002585}
- {id: 3, label: LOWBODY, length: 0.07141788342497472, volume: 0.20155461611891445,
  height: 0.5760658914728681}
- {id: 4, label: BODY, length: 0.014601576684919706, volume: 0.01909177689894995,
  height: 0.6847545219638241}
- {id: 5, label: HEAD, length: 0.07776681898735335, volume: 0.1176871675985272, height: 0.7906976744186047}
- {id: 6, label: LEG_A, length: 0.23441699193517646, volume: 0.24587481249147686,
  height: 0.22989341085271314}
- {id: 7, label: LEG_B, length: 0.23472340797465052, volume: 0.2308741306423019, height: 0.23916490486257921}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
