id: syn-2057
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.15962507328900155, volume: 0.09909394372913687,
  height: 0.8002109704641347}
- {id: 1, label: LEG_B, length: 0.24969904023649378, volume: 0.25083452551263713,
  height: 0.26107594936708856}
- {id: 2, label: BODY, length: 0.07805394977390302, volume: 0.18397711015736767, height: 0.6530854430379746}
- {id: 3, label: HEAD_UPARM, length: 0.2633318315678055, volume: 0.22403433476394852,
  height: 0.8936170212765958}
- {id: 4, label: LEG_A, length: 0.24929010513279612, volume: 0.24206008583690988,
  height: 0.26107594936708856}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
