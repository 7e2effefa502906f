id: syn-3061
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1762401450987601, volume: 0.10719162494310422, height: 0.7334152334152333}
- {id: 1, label: LEG_B, length: 0.24933655858277387, volume: 0.25451373084509177,
  height: 0.25955955955955956}
- {id: 2, label: BODY, length: 0.07548501664094344, volume: 0.1822940373236231, height: 0.6489136195018549}
- {id: 3, label: HEAD, length: 0.07678992604399419, volume: 0.11750872401759975, height: 0.8910969793322733}
- {id: 4, label: ARM_A, length: 0.17338972516191614, volume: 0.10400546199362767,
  height: 0.7334152334152333}
- {id: 5, label: LEG_A, length: 0.22425711957649175, volume: 0.2335002275830678, height: 0.2703681942812379}
- {id: 6, label: UNLABELED, length: 0.024501508895120504, volume: 0.0009861932938856016,
  height: 0.5567567567567567}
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
- [4, 6]
