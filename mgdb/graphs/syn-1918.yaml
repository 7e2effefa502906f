id: syn-1918
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1763994362103017, volume: 0.11851984268859492, height: 0.49168297455968707}
- {id: 1, label: LEG_B, length: 0.1517509887228718, volume: 0.08089023954236682, height: 0.1415525114155251}
- {id: 2, label: LEG_A, length: 0.08870756496277703, volume: 0.17179120486235253,
  height: 0.33985649054142203}
- {id: 3, label: HEAD, length: 0.08937656462779876, volume: 0.12039685377189847, height: 0.7252215954875103}
- {id: 4, label: BODY, length: 0.06906702154561328, volume: 0.15632820879513765, height: 0.5003261578604045}
- {id: 5, label: LEG_A, length: 0.23946113877932715, volume: 0.2525026814444047, height: 0.20624048706240491}
- {id: 6, label: ARM_A, length: 0.18523728515131035, volume: 0.0995709688952449, height: 0.7949624392399468}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
