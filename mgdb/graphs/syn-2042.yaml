id: syn-2042
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.19938614201405988, volume: 0.15933246317359687,
  height: 0.6977016542233933}
- {id: 1, label: LEG_A, length: 0.23350681647284766, volume: 0.19196345329106845,
  height: 0.23696271522358484}
- {id: 2, label: BODY, length: 0.07969651023171748, volume: 0.14422897631922432, height: 0.629744651483782}
- {id: 3, label: LEG_A, length: 0.01960868364761518, volume: 0.01249300764497483,
  height: 0.5072463768115942}
- {id: 4, label: ARM_A, length: 0.021507079237949867, volume: 0.022561998881223195,
  height: 0.7478260869565219}
- {id: 5, label: HEAD_UPARM, length: 0.08559903158895919, volume: 0.15224687674808876,
  height: 0.8840579710144928}
- {id: 6, label: LEG_B, length: 0.2427266026179085, volume: 0.23932500466157003, height: 0.2734069473199908}
- {id: 7, label: ARM_B, length: 0.11796913418894223, volume: 0.0778482192802536, height: 0.682608695652174}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 6]
- [4, 5]
- [4, 7]
