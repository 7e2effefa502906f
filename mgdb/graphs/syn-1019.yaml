id: syn-1019
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.2554427947213975, volume: 0.21777255469173748, height: 0.44777209642074517}
- {id: 1, label: BODY_ARM, length: 0.09976407511891151, volume: 0.19833664798408965,
  height: 0.6824324324324325}
- {id: 2, label: LEG_A, length: 0.3222663109709404, volume: 0.29515458325800037, height: 0.29054054054054057}
- {id: 3, label: HEAD_UPARM, length: 0.11179118589680609, volume: 0.1819743265232327,
  height: 0.891891891891892}
- {id: 4, label: ARM_A, length: 0.21073563329194447, volume: 0.10676188754293979,
  height: 0.8411138411138412}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
