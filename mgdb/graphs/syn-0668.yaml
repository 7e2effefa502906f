id: syn-0668
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19119592617850217, volume: 0.10023785253143051,
  height: 0.7521008403361346}
- {id: 1, label: LEG_B, length: 0.24307433862216515, volume: 0.24544115981424852,
  height: 0.22857142857142848}
- {id: 2, label: BODY, length: 0.08710000715739151, volume: 0.2144070676180768, height: 0.5721288515406163}
- {id: 3, label: HEAD, length: 0.07377965423327576, volume: 0.11450900441726129, height: 0.7730158730158732}
- {id: 4, label: LEG_A, length: 0.2336825200579455, volume: 0.2202967493487371, height: 0.2380952380952381}
- {id: 5, label: ARM_A, length: 0.17116755375071988, volume: 0.10510816627024577,
  height: 0.8337438423645319}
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
