id: syn-3729
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.14925315624147845, volume: 0.11443818559146161,
  height: 0.6706666666666665}
- {id: 1, label: LEG_B, length: 0.23759199292997651, volume: 0.249392232434035, height: 0.25654320987654317}
- {id: 2, label: LOWBODY, length: 0.06718631410107509, volume: 0.13513193003261192,
  height: 0.6265185185185186}
- {id: 3, label: HEAD, length: 0.08982083213289872, volume: 0.12748295286095465, height: 0.8726666666666665}
- {id: 4, label: BODY, length: 0.020173834552556974, volume: 0.012333234509338868,
  height: 0.7533333333333333}
- {id: 5, label: LEG_A, length: 0.21338538091903686, volume: 0.19246961162170176,
  height: 0.26098765432098775}
- {id: 6, label: ARM_A, length: 0.17166954092497613, volume: 0.13187073821523868,
  height: 0.6960130718954248}
- {id: 7, label: LOWBODY, length: 0.05091894819800129, volume: 0.03688111473465758,
  height: 0.7253333333333333}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
