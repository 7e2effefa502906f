id: syn-1026
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.022263885365375692, volume: 0.0008014247551202138,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.021793383959729497, volume: 0.0009795191451469278,
  height: 0.5743243243243243}
- {id: 2, label: UNLABELED, length: 0.023815541156042654, volume: 0.001157613535173642,
  height: 0.6013513513513513}
- {id: 3, label: UNLABELED, length: 0.013337651644159561, volume: 0.001157613535173642,
  height: 0.608108108108108}
- {id: 4, label: ARM_B, length: 0.15691175445018185, volume: 0.093766696349065, height: 0.7539414414414415}
- {id: 5, label: LEG_B, length: 0.23083668179864433, volume: 0.2325912733748887, height: 0.451398767188241}
- {id: 6, label: BODY, length: 0.04095395774377116, volume: 0.06660730186999109, height: 0.7567567567567567}
- {id: 7, label: HEAD_UPARM, length: 0.09048720188437182, volume: 0.16331255565449687,
  height: 0.8986486486486487}
- {id: 8, label: LOWARM_A, length: 0.05497114931507903, volume: 0.0976847729296527,
  height: 0.6545045045045045}
- {id: 9, label: LEG_A, length: 0.27009545512565114, volume: 0.2692787177203918, height: 0.28448448448448443}
- {id: 10, label: ARM_A, length: 0.07453333755699322, volume: 0.07266251113089937,
  height: 0.7173423423423423}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 7]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 8]
- [6, 10]
- [8, 9]
- [8, 10]
