id: syn-0143
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: BODY_ARM, length: 0.08923165031190933, volume: 0.19831996945399002,
  height: 0.6688311688311689}
- {id: 1, label: LEG_B, length: 0.28761664494525785, volume: 0.23993890798014508,
  height: 0.2683982683982684}
- {id: 2, label: HEAD_UPARM, length: 0.12125371083479727, volume: 0.20778923253150053,
  height: 0.888961038961039}
- {id: 3, label: LEG_A, length: 0.28761664494525785, volume: 0.239327987781596, height: 0.2683982683982684}
- {id: 4, label: ARM_A, length: 0.21428134896277773, volume: 0.11462390225276821,
  height: 0.844857844857845}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
