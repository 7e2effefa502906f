id: syn-2650
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17514112182116845, volume: 0.10381679389312976,
  height: 0.6906249999999999}
- {id: 1, label: LEG_B, length: 0.2425293706765181, volume: 0.2587277353689567, height: 0.24558423913043476}
- {id: 2, label: BODY, length: 0.07503653445413637, volume: 0.18147582697201017, height: 0.6025390625}
- {id: 3, label: HEAD, length: 0.08028946660562565, volume: 0.10982188295165393, height: 0.874080882352941}
- {id: 4, label: LEG_A, length: 0.25186238462138316, volume: 0.24600508905852414,
  height: 0.24524456521739127}
- {id: 5, label: ARM_A, length: 0.17514112182116842, volume: 0.10015267175572518,
  height: 0.6906249999999999}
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
