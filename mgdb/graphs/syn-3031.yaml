id: syn-3031
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1781458375378538, volume: 0.10762128207068797, height: 0.7204391891891893}
- {id: 1, label: LEG_B, length: 0.2564436259022135, volume: 0.2538409142511163, height: 0.25955955955955956}
- {id: 2, label: BODY, length: 0.07763663491114627, volume: 0.1820177098312268, height: 0.6489136195018549}
- {id: 3, label: HEAD, length: 0.0789787393369645, volume: 0.11723302807840763, height: 0.8910969793322733}
- {id: 4, label: ARM_A, length: 0.17814583753785376, volume: 0.10565352304548552,
  height: 0.7204391891891893}
- {id: 5, label: LEG_A, length: 0.23064932477396824, volume: 0.23363354272307574,
  height: 0.2703681942812379}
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
