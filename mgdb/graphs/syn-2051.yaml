id: syn-2051
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.17553074804369226, volume: 0.10554474708171208,
  height: 0.8336917562724013}
- {id: 1, label: LEG_B, length: 0.26106859243039027, volume: 0.2577821011673152, height: 0.22614379084967318}
- {id: 2, label: BODY, length: 0.07914816897379537, volume: 0.1730544747081712, height: 0.5840277777777778}
- {id: 3, label: HEAD_UPARM, length: 0.26165511339729264, volume: 0.22811284046692606,
  height: 0.7860520094562649}
- {id: 4, label: LEG_A, length: 0.22259737715482958, volume: 0.2355058365758755, height: 0.38762626262626265}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
