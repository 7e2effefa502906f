id: syn-2268
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.12048876999328348, volume: 0.20903563457246213,
  height: 0.8673890608875129}
- {id: 1, label: LEG_B, length: 0.26032440925712136, volume: 0.23658893250211654,
  height: 0.27260348583877997}
- {id: 2, label: BODY_ARM, length: 0.0963737743352233, volume: 0.19002539829138768,
  height: 0.6176470588235295}
- {id: 3, label: ARM_A, length: 0.2501739763726078, volume: 0.12268144385438315, height: 0.8200980392156864}
- {id: 4, label: LEG_A, length: 0.27263907004176413, volume: 0.24166859077965058,
  height: 0.2601626016260162}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
