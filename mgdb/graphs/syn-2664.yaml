id: syn-2664
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1591281288599688, volume: 0.10477624784853702, height: 0.6043650793650794}
- {id: 1, label: LEG_B, length: 0.2551475701846037, volume: 0.24472891566265065, height: 0.21811594202898546}
- {id: 2, label: BODY, length: 0.07669541200407982, volume: 0.1843803786574871, height: 0.5284722222222221}
- {id: 3, label: HEAD, length: 0.08398721004603606, volume: 0.11897590361445785, height: 0.7271604938271604}
- {id: 4, label: LEG_A, length: 0.2345643207643669, volume: 0.2520438898450947, height: 0.23309692671394805}
- {id: 5, label: ARM_A, length: 0.19047735814094474, volume: 0.09509466437177282,
  height: 0.8074074074074072}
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
