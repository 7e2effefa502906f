id: syn-0662
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16787183109258674, volume: 0.102424035506999, height: 0.7248576850094878}
- {id: 1, label: LEG_B, length: 0.2739489272408098, volume: 0.26641629680209405, height: 0.23186274509803928}
- {id: 2, label: BODY, length: 0.07821159402850347, volume: 0.16592693752133839, height: 0.5890196078431372}
- {id: 3, label: LEG_A, length: 0.22516261248879751, volume: 0.24467964037783094,
  height: 0.3897058823529412}
- {id: 4, label: HEAD, length: 0.07957796887149003, volume: 0.12074655741436215, height: 0.7756862745098041}
- {id: 5, label: ARM_A, length: 0.17522706627781248, volume: 0.09980653237737569,
  height: 0.8411764705882354}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
