id: syn-1397
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.017753480969089314, volume: 0.003616878767582049,
  height: 0.5563380281690141}
- {id: 1, label: UNLABELED, length: 0.0163925649781174, volume: 0.0008037508372404553,
  height: 0.5563380281690141}
- {id: 2, label: ARM_B, length: 0.15046852752380516, volume: 0.09524447421299397,
  height: 0.7258938244853738}
- {id: 3, label: LEG_B, length: 0.2446165435342759, volume: 0.2309444072337575, height: 0.24759669125866307}
- {id: 4, label: BODY, length: 0.08693962656134295, volume: 0.220629604822505, height: 0.6411058946270214}
- {id: 5, label: HEAD, length: 0.07737672513476668, volume: 0.10770261219022102, height: 0.8934859154929576}
- {id: 6, label: LEG_A, length: 0.2395914387966799, volume: 0.2440723375753516, height: 0.285958173282117}
- {id: 7, label: ARM_A, length: 0.1668610925019226, volume: 0.09698593436034829, height: 0.707625060709082}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
