id: syn-3998
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.15350728023329094, volume: 0.09617108464592138,
  height: 0.722051282051282}
- {id: 1, label: UNLABELED, length: 0.016631182850077943, volume: 0.009348187988218721,
  height: 0.8266666666666667}
- {id: 2, label: HEAD, length: 0.07856177346178313, volume: 0.11281854270713279, height: 0.92}
- {id: 3, label: LEG_A, length: 0.21888836458299832, volume: 0.13049045972595721,
  height: 0.19695906432748533}
- {id: 4, label: LEG_B, length: 0.18412609446727451, volume: 0.13932641823536945,
  height: 0.26682539682539685}
- {id: 5, label: BODY_LEGS, length: 0.16002586357482593, volume: 0.39236778076578305,
  height: 0.6330158730158729}
- {id: 6, label: ARM_B, length: 0.18825944082974921, volume: 0.11947752593161735,
  height: 0.8478160919540229}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
