id: syn-1395
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.026667709804571806, volume: 0.0016120365394948952,
  height: 0.5666666666666665}
- {id: 1, label: ARM_B, length: 0.17054195994983348, volume: 0.10048361096184846,
  height: 0.7338638373121134}
- {id: 2, label: LEG_B, length: 0.24753859955034876, volume: 0.2606125738850081, height: 0.26018099547511314}
- {id: 3, label: BODY, length: 0.07480181744597042, volume: 0.19169801182160132, height: 0.6802413273001509}
- {id: 4, label: LEG_A, length: 0.20434175761303772, volume: 0.24019344438473939,
  height: 0.4687304565353346}
- {id: 5, label: HEAD, length: 0.07849004346309105, volume: 0.1070660934981193, height: 0.9030448717948717}
- {id: 6, label: ARM_A, length: 0.1709504023685749, volume: 0.09752821063944116, height: 0.733863837312113}
- {id: 7, label: UNLABELED, length: 0.026667709804571806, volume: 0.0008060182697474476,
  height: 0.5666666666666665}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
