id: syn-2064
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17465290693296207, volume: 0.10662545875989957,
  height: 0.8336917562724013}
- {id: 1, label: LEG_A, length: 0.2597280061394143, volume: 0.26028587985319684, height: 0.22614379084967318}
- {id: 2, label: BODY, length: 0.0756670311232355, volume: 0.16100057948618893, height: 0.5840277777777778}
- {id: 3, label: HEAD, length: 0.07483676342479222, volume: 0.11666988603438287, height: 0.7715277777777777}
- {id: 4, label: LEG_A, length: 0.019240184433792027, volume: 0.017481166698860347,
  height: 0.4925925925925925}
- {id: 5, label: ARM_A, length: 0.19292814284204296, volume: 0.1513424763376473, height: 0.6334455667789002}
- {id: 6, label: LEG_B, length: 0.20294696510376087, volume: 0.18659455282982426,
  height: 0.37731481481481477}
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
- [4, 5]
- [4, 6]
- [5, 6]
