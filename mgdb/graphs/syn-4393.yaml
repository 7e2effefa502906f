id: syn-4393
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1680
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1680
nodes:
- {id: 0, label: LEG_B, length: 0.25718628161297424, volume: 0.24595209420580752,
  height: 0.26938775510204077}
- {id: 1, label: LEG_A, length: 0.2387881419748296, volume: 0.23725411481332795, height: 0.28325925925925916}
- {id: 2, label: LOWBODY, length: 0.08101105557690273, volume: 0.20219456710825637,
  height: 0.6738888888888889}
- {id: 3, label: ARM_B, length: 0.18240735940794425, volume: 0.10611534858825102,
  height: 0.8094444444444444}
- {id: 4, label: BODY, length: 0.015120399288995695, volume: 0.016191623176769702,
  height: 0.7985185185185185}
- {id: 5, label: HEAD, length: 0.07689229138215656, volume: 0.11427806771042417, height: 0.9066666666666666}
- {id: 6, label: ARM_A, length: 0.14859447075619708, volume: 0.07801418439716311,
  height: 0.7687179487179487}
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
