id: syn-1099
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17411575459801937, volume: 0.11028958718422674,
  height: 0.7432488574989615}
- {id: 1, label: LEG_B, length: 0.23921283932129914, volume: 0.23827127893671335,
  height: 0.22432587492828446}
- {id: 2, label: LOWBODY, length: 0.07758413307306081, volume: 0.1992782325499516,
  height: 0.5602409638554217}
- {id: 3, label: BODY, length: 0.016668459907157294, volume: 0.011442654695889447,
  height: 0.6639892904953145}
- {id: 4, label: HEAD, length: 0.07912136314985879, volume: 0.1249009770266702, height: 0.7705488621151273}
- {id: 5, label: LEG_A, length: 0.23473906612499143, volume: 0.2182906434292756, height: 0.23493975903614459}
- {id: 6, label: ARM_A, length: 0.17855838382561318, volume: 0.09752662617727315,
  height: 0.8374928284566838}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
