id: syn-1098
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l+arms_raised+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
  left_arm_pose: arms_raised
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18768998428579722, volume: 0.10871281916293764,
  height: 0.6852866009492515}
- {id: 1, label: LEG_B, length: 0.23023686896492238, volume: 0.223567605510222, height: 0.23493975903614459}
- {id: 2, label: BODY, length: 0.08513170620366915, volume: 0.2121610950250066, height: 0.5669737774627923}
- {id: 3, label: HEAD, length: 0.07999213688365067, volume: 0.12213740458015268, height: 0.7702811244979921}
- {id: 4, label: LEG_A, length: 0.2346248370615008, volume: 0.23269281389839433, height: 0.22403901319563968}
- {id: 5, label: ARM_A, length: 0.18232446660045984, volume: 0.10072826182328684,
  height: 0.83174075612796}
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
