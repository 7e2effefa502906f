id: syn-0573
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24287486441779008, volume: 0.09576961714477061,
  height: 0.8773273693038859}
- {id: 1, label: BODY, length: 0.08084831075554243, volume: 0.03516017412657663, height: 0.7637685211070732}
- {id: 2, label: BODY_LEGS, length: 0.3436782872435425, volume: 0.6603415559772297,
  height: 0.3640933936163034}
- {id: 3, label: HEAD, length: 0.09795700679623692, volume: 0.11385199240986715, height: 0.8960371819960861}
- {id: 4, label: ARM_A, length: 0.2346415307868882, volume: 0.09487666034155598, height: 0.8765445904389154}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
