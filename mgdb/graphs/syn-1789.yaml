id: syn-1789
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17474614284085055, volume: 0.10718011951057572,
  height: 0.7360919540229887}
- {id: 1, label: LEG_B, length: 0.2196361357836221, volume: 0.2357962629232666, height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.08268504893450178, volume: 0.1955800056909798, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.07756526731321114, volume: 0.11619083752252679, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.27062126228696376, volume: 0.23959024945461443,
  height: 0.25711583924349873}
- {id: 5, label: ARM_A, length: 0.1747461428408506, volume: 0.10566252489803661, height: 0.7360919540229887}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
