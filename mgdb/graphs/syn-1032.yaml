id: syn-1032
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.11017949567724127, volume: 0.10557834290401967,
  height: 0.6327485380116957}
- {id: 1, label: LEG_B, length: 0.2953720142333982, volume: 0.26800656275635765, height: 0.24608819345661456}
- {id: 2, label: BODY, length: 0.05913599289616386, volume: 0.053404429860541426,
  height: 0.5719298245614035}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.13090084912414837, volume: 0.21632485643970467,
  height: 0.8411819021237303}
- {id: 4, label: LEG_A, length: 0.29423215239180706, volume: 0.25447087776866284,
  height: 0.24608819345661456}
- {id: 5, label: ARM_A, length: 0.11017949567724127, volume: 0.10221493027071368,
  height: 0.6327485380116957}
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
