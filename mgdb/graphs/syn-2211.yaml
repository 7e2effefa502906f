id: syn-2211
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17921496520069813, volume: 0.10983191342390054,
  height: 0.6345838069976}
- {id: 1, label: LOWBODY, length: 0.0760588883125774, volume: 0.16286744953565124,
  height: 0.571916971916972}
- {id: 2, label: LEG_B, length: 0.25087082218088036, volume: 0.2528206309002994, height: 0.23695054945054944}
- {id: 3, label: BODY, length: 0.02238008099664656, volume: 0.03192877427277612, height: 0.6749084249084248}
- {id: 4, label: LEG_A, length: 0.22226598979534773, volume: 0.23524445467802596,
  height: 0.40137362637362634}
- {id: 5, label: HEAD, length: 0.08545348720341099, volume: 0.12610330800521916, height: 0.7747252747252746}
- {id: 6, label: ARM_A, length: 0.16375576631043884, volume: 0.08120346918412773,
  height: 0.8461538461538461}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
