id: syn-3027
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17186934938044868, volume: 0.10868741952586533,
  height: 0.8352812271731189}
- {id: 1, label: LEG_B, length: 0.2614445411263767, volume: 0.25357873210633947, height: 0.25955955955955956}
- {id: 2, label: BODY, length: 0.0791506293733366, volume: 0.17761114898129213, height: 0.6489136195018549}
- {id: 3, label: HEAD, length: 0.08051890621982576, volume: 0.12012421419374383, height: 0.8910969793322733}
- {id: 4, label: ARM_A, length: 0.1718693493804487, volume: 0.106869650836931, height: 0.8352812271731189}
- {id: 5, label: LEG_A, length: 0.23514722451956369, volume: 0.2331288343558282, height: 0.2703681942812379}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
