id: syn-3219
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17703700075790701, volume: 0.09937936384794414,
  height: 0.8502290950744559}
- {id: 1, label: UNLABELED, length: 0.015950600720752692, volume: 0.009309542280837859,
  height: 0.6804123711340206}
- {id: 2, label: LEG_B, length: 0.24713461679961785, volume: 0.26881303335919315,
  height: 0.23444062619320344}
- {id: 3, label: HEAD, length: 0.07552218569724195, volume: 0.12009309542280838, height: 0.7731958762886598}
- {id: 4, label: BODY, length: 0.06755482694121277, volume: 0.16858029480217224, height: 0.5876288659793814}
- {id: 5, label: LEG_A, length: 0.210726396634485, volume: 0.2378588052754073, height: 0.40026893769610034}
- {id: 6, label: ARM_A, length: 0.154490595534793, volume: 0.09224204809930178, height: 0.748586631193881}
- {id: 7, label: UNLABELED, length: 0.019091805063691444, volume: 0.00108611326609775,
  height: 0.7835051546391752}
- {id: 8, label: UNLABELED, length: 0.032491971850298146, volume: 0.0026377036462373934,
  height: 0.784977908689249}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
