id: syn-1663
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1790145918492454, volume: 0.09775144742156994, height: 0.8336353751359188}
- {id: 1, label: LEG_B, length: 0.2564216639018891, volume: 0.2634980476639289, height: 0.2280237937871778}
- {id: 2, label: BODY, length: 0.07748612348628786, volume: 0.18486602935236301, height: 0.5961665565102446}
- {id: 3, label: LOWBODY, length: 0.018202426530723362, volume: 0.016965127238454288,
  height: 0.49438202247191004}
- {id: 4, label: HEAD, length: 0.08130670360540558, volume: 0.10744580584354382, height: 0.7914325842696629}
- {id: 5, label: ARM_A, length: 0.19367313898534988, volume: 0.13827925138009964,
  height: 0.6322778345250255}
- {id: 6, label: LEG_A, length: 0.19389535164109883, volume: 0.19119429110004038,
  height: 0.40390301596688344}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
