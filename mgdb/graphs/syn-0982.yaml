id: syn-0982
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18279507499275005, volume: 0.10605794556628621,
  height: 0.7343283582089551}
- {id: 1, label: BODY, length: 0.08034819417851326, volume: 0.19367866549604917, height: 0.650186567164179}
- {id: 2, label: HEAD, length: 0.07160467124114868, volume: 0.11870061457418787, height: 0.8945273631840797}
- {id: 3, label: LEG_B, length: 0.24964156214782887, volume: 0.2535557506584723, height: 0.2672005824535857}
- {id: 4, label: ARM_A, length: 0.1827950749927501, volume: 0.10649692712906056, height: 0.7343283582089551}
- {id: 5, label: LEG_A, length: 0.2328154224470091, volume: 0.2215100965759438, height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
