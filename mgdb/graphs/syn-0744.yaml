id: syn-0744
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16660772779488325, volume: 0.10117218618413565,
  height: 0.8700590640617902}
- {id: 1, label: LEG_B, length: 0.22426338847304603, volume: 0.2520769318311141, height: 0.4665492957746479}
- {id: 2, label: BODY, length: 0.0757888826717763, volume: 0.166040742005235, height: 0.7051643192488263}
- {id: 3, label: HEAD, length: 0.10769474782018731, volume: 0.11778764083304881, height: 0.9408450704225353}
- {id: 4, label: LEG_A, length: 0.25936148472745235, volume: 0.263684989188574, height: 0.27758215962441324}
- {id: 5, label: ARM_A, length: 0.16628376851265475, volume: 0.09923750995789235,
  height: 0.8953722334004026}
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
