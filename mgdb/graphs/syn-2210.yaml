id: syn-2210
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17011259514481444, volume: 0.09884332281808622,
  height: 0.6292134831460673}
- {id: 1, label: LEG_B, length: 0.24488063015868305, volume: 0.2371188222923239, height: 0.24157303370786515}
- {id: 2, label: BODY, length: 0.08341953620337271, volume: 0.19453207150368035, height: 0.5736946463978849}
- {id: 3, label: HEAD, length: 0.08180354397454262, volume: 0.12513144058885387, height: 0.7689606741573033}
- {id: 4, label: ARM_A, length: 0.17313584838436558, volume: 0.10687997596514948,
  height: 0.8318231243204058}
- {id: 5, label: LEG_A, length: 0.24664784613422155, volume: 0.23749436683190628,
  height: 0.22830504422663153}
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
