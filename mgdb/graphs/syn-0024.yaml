id: syn-0024
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.17552881835655607, volume: 0.0954903147699758, height: 0.8230414746543779}
- {id: 1, label: LEG_B, length: 0.2623949015779636, volume: 0.24152542372881355, height: 0.27446808510638293}
- {id: 2, label: BODY, length: 0.09001751824815465, volume: 0.2298728813559322, height: 0.7214285714285715}
- {id: 3, label: HEAD_UPARM, length: 0.20921862382098175, volume: 0.20323849878934624,
  height: 0.9654761904761908}
- {id: 4, label: LEG_A, length: 0.26284013799634387, volume: 0.2298728813559322, height: 0.27446808510638293}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
