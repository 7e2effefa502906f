id: syn-1883
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.21521368371683158, volume: 0.1894248081114375, height: 0.39274891774891774}
- {id: 1, label: ARM_B, length: 0.1905872522406264, volume: 0.16393442622950818, height: 0.7340208810797044}
- {id: 2, label: UNLABELED, length: 0.014496323580878252, volume: 0.00881265990713541,
  height: 0.5699855699855699}
- {id: 3, label: BODY, length: 0.06996846211830882, volume: 0.14858334122998199, height: 0.6826298701298701}
- {id: 4, label: HEAD, length: 0.07223268094520814, volume: 0.11456457879276036, height: 0.9017857142857142}
- {id: 5, label: UNLABELED, length: 0.011470764682656554, volume: 0.006538425092390789,
  height: 0.5714285714285714}
- {id: 6, label: ARM_A, length: 0.1926124179271685, volume: 0.1613759120629205, height: 0.7298701298701299}
- {id: 7, label: LEG_A, length: 0.2334184147883219, volume: 0.20676584857386526, height: 0.2509939040551285}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
