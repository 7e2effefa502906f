id: syn-3904
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1890
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1890
nodes:
- {id: 0, label: HEAD, length: 0.08473787720812404, volume: 0.12787524366471734, height: 0.7440476190476191}
- {id: 1, label: ARM_B, length: 0.19424313593693343, volume: 0.08901884340480831,
  height: 0.825652841781874}
- {id: 2, label: BODY, length: 0.014069469385568254, volume: 0.010786224821312541,
  height: 0.6428571428571428}
- {id: 3, label: ARM_A, length: 0.1818028578719635, volume: 0.10994152046783626, height: 0.797222222222222}
- {id: 4, label: BODY_LEGS, length: 0.1712300637696143, volume: 0.4456140350877193,
  height: 0.47619047619047616}
- {id: 5, label: LEG_A, length: 0.1757051249152575, volume: 0.1105912930474334, height: 0.13636363636363633}
- {id: 6, label: LEG_B, length: 0.17821147091253906, volume: 0.10617283950617283,
  height: 0.14248511904761907}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
