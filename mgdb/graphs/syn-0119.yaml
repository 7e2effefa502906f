id: syn-0119
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17105163624619668, volume: 0.10283911671924291,
  height: 0.7442922374429224}
- {id: 1, label: LEG_B, length: 0.24539774975073633, volume: 0.24526813880126183,
  height: 0.40288022479803315}
- {id: 2, label: BODY, length: 0.08480522714014899, volume: 0.2001577287066246, height: 0.6789383561643836}
- {id: 3, label: HEAD, length: 0.07990408237158309, volume: 0.10867507886435332, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.262507702051344, volume: 0.24290220820189276, height: 0.26891006551518754}
- {id: 5, label: ARM_A, length: 0.1563336024399909, volume: 0.10015772870662461, height: 0.756164383561644}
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
