id: syn-4202
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.18422204061460717, volume: 0.08319604612850082,
  height: 0.8195592286501377}
- {id: 1, label: BODY, length: 0.019912651566434687, volume: 0.025260845689181768,
  height: 0.6420454545454545}
- {id: 2, label: HEAD, length: 0.07517693139364773, volume: 0.11902800658978582, height: 0.7386363636363636}
- {id: 3, label: LEG_B, length: 0.24032794627652024, volume: 0.2545304777594728, height: 0.24405991735537197}
- {id: 4, label: LOWBODY, length: 0.07954328331157624, volume: 0.18478857770455792,
  height: 0.5397727272727273}
- {id: 5, label: LEG_A, length: 0.22649777052874281, volume: 0.2313289401427787, height: 0.21696617336152213}
- {id: 6, label: ARM_A, length: 0.17431937630847105, volume: 0.10186710598572213,
  height: 0.7806818181818181}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
