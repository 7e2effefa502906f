id: syn-1012
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.024790317775256265, volume: 0.001180852030157144,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.024266425419171223, volume: 0.000999182487056045,
  height: 0.5743243243243243}
- {id: 2, label: ARM_A, length: 0.19327691905025285, volume: 0.10664002180034515,
  height: 0.7432432432432433}
- {id: 3, label: BODY_ARM, length: 0.09677603411673916, volume: 0.1985648106095013,
  height: 0.6824324324324325}
- {id: 4, label: HEAD_UPARM, length: 0.10446356251477903, volume: 0.17912616949768367,
  height: 0.891891891891892}
- {id: 5, label: LEG_B, length: 0.31261408947084396, volume: 0.298028885457353, height: 0.29054054054054057}
- {id: 6, label: LEG_A, length: 0.2438126516529575, volume: 0.21546007811790352, height: 0.44777209642074517}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
