id: syn-3635
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1755472558408519, volume: 0.15937780436733476, height: 0.7241417253521127}
- {id: 1, label: BODY, length: 0.016568337788430358, volume: 0.012922524678432547,
  height: 0.7535211267605633}
- {id: 2, label: HEAD, length: 0.08027654522955883, volume: 0.1269518396649716, height: 0.8873239436619719}
- {id: 3, label: LEG_B, length: 0.23975012934028211, volume: 0.21178582111875563,
  height: 0.2651248399487836}
- {id: 4, label: LOWBODY, length: 0.06516110483161, volume: 0.11965300628178285, height: 0.6470747562296858}
- {id: 5, label: LEG_A, length: 0.24231062913852608, volume: 0.24941669159437635,
  height: 0.29728370221327977}
- {id: 6, label: ARM_A, length: 0.18038599783074064, volume: 0.1198923122943464, height: 0.8378378378378377}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
