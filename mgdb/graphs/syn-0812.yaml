id: syn-0812
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17066464651426222, volume: 0.100178691087782, height: 0.8408613445378152}
- {id: 1, label: LEG_B, length: 0.2638975198338309, volume: 0.25854366763457676, height: 0.23186274509803928}
- {id: 2, label: BODY, length: 0.06589189817002927, volume: 0.1503238775966049, height: 0.583403361344538}
- {id: 3, label: HEAD, length: 0.08335325836180431, volume: 0.11994639267366541, height: 0.7700367647058823}
- {id: 4, label: ARM_A, length: 0.1920851520038194, volume: 0.15925843198570472, height: 0.6377144607843138}
- {id: 5, label: LOWARM_A, length: 0.023674684477441678, volume: 0.03339289702926067,
  height: 0.4950980392156863}
- {id: 6, label: LEG_A, length: 0.20043284063881217, volume: 0.17835604199240565,
  height: 0.38102808691043993}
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
- [4, 5]
- [4, 6]
- [5, 6]
