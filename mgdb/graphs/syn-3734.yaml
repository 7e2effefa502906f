id: syn-3734
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.014550153273608459, volume: 0.00042774213260006114,
  height: 0.8945783132530122}
- {id: 1, label: ARM_B, length: 0.1870695525035384, volume: 0.10809654750992974, height: 0.8710397144132085}
- {id: 2, label: UNLABELED, length: 0.013311000627486622, volume: 0.00036663611365719525,
  height: 0.9036144578313253}
- {id: 3, label: LEG_A, length: 0.24820962896801568, volume: 0.2670333027803239, height: 0.2725517454433117}
- {id: 4, label: LOWBODY, length: 0.061652354772107835, volume: 0.1428658722884204,
  height: 0.6746987951807228}
- {id: 5, label: BODY, length: 0.01567275335635007, volume: 0.017293003360831043,
  height: 0.783132530120482}
- {id: 6, label: HEAD, length: 0.08182816960573917, volume: 0.11970669110907425, height: 0.9031419796834397}
- {id: 7, label: LEG_A, length: 0.021329444188052573, volume: 0.02340360525511763,
  height: 0.5763052208835341}
- {id: 8, label: ARM_A, length: 0.169548497961485, volume: 0.14384356859150627, height: 0.7405104288120223}
- {id: 9, label: LEG_B, length: 0.18682844474361612, volume: 0.1769630308585396, height: 0.44825455668829156}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
