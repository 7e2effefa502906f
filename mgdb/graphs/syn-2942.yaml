id: syn-2942
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.22220157132289173, volume: 0.20116183808743576,
  height: 0.2500401606425703}
- {id: 1, label: ARM_B, length: 0.18501310464196266, volume: 0.15416697698666865,
  height: 0.7327596098680436}
- {id: 2, label: LOWBODY, length: 0.01314614122527203, volume: 0.013033440083414017,
  height: 0.5568942436412315}
- {id: 3, label: BODY, length: 0.07271754254000137, volume: 0.15878453861622105, height: 0.6693440428380188}
- {id: 4, label: HEAD, length: 0.0835784198757035, volume: 0.11618380874357638, height: 0.9023462270133165}
- {id: 5, label: UNLABELED, length: 0.013146141225272025, volume: 0.0076711104490951075,
  height: 0.5568942436412315}
- {id: 6, label: ARM_A, length: 0.18799550784600477, volume: 0.15156028896998586,
  height: 0.7298081213743864}
- {id: 7, label: LEG_A, length: 0.22220157132289178, volume: 0.1974379980636032, height: 0.24979919678714863}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
