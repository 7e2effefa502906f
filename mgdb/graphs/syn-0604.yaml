id: syn-0604
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.19049751661590641, volume: 0.10946678716674196,
  height: 0.7610958904109589}
- {id: 1, label: LEG_B, length: 0.28382165255151837, volume: 0.24514234071396293,
  height: 0.40699351117519833}
- {id: 2, label: BODY_ARM, length: 0.10396815690945353, volume: 0.22333935833709895,
  height: 0.678082191780822}
- {id: 3, label: HEAD_UPARM, length: 0.10964522427760667, volume: 0.17668323542702213,
  height: 0.8904109589041096}
- {id: 4, label: LEG_A, length: 0.3120674496455151, volume: 0.24536827835517394, height: 0.26891006551518754}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
