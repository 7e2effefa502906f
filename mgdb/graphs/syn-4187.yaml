id: syn-4187
topology: ARM*2+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 270
nodes:
- {id: 0, label: UNLABELED, length: 0.024557572511847366, volume: 0.0009928021841648052,
  height: 0.6567164179104478}
- {id: 1, label: UNLABELED, length: 0.015912136440907387, volume: 0.0014892032762472078,
  height: 0.6716417910447761}
- {id: 2, label: UNLABELED, length: 0.016723044146811295, volume: 0.0014892032762472078,
  height: 0.7052238805970148}
- {id: 3, label: ARM_B, length: 0.12916083923175173, volume: 0.09171010176222387,
  height: 0.7663854639844258}
- {id: 4, label: ARM_A, length: 0.17763715538540117, volume: 0.09717051377513032,
  height: 0.699297629499561}
- {id: 5, label: LEG_A, length: 0.2333926730629442, volume: 0.22102258624968976, height: 0.3993668023518769}
- {id: 6, label: LEG_A, length: 0.10422437247692486, volume: 0.06018863241499132,
  height: 0.12761194029850745}
- {id: 7, label: LEG_B, length: 0.0647257674154173, volume: 0.08922809630181187, height: 0.3511608623548922}
- {id: 8, label: HEAD, length: 0.07144531054883405, volume: 0.10610573343261356, height: 0.9019189765458422}
- {id: 9, label: BODY, length: 0.09006430793835547, volume: 0.2313229089103996, height: 0.6570090722856305}
- {id: 10, label: LEG_A, length: 0.04026907873319083, volume: 0.022462149416728718,
  height: 0.39090262970859985}
- {id: 11, label: LEG_B, length: 0.03188774210761445, volume: 0.0768180689997518,
  height: 0.4842454394693201}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 8]
- [3, 9]
- [4, 8]
- [4, 9]
- [5, 6]
- [5, 7]
- [5, 9]
- [5, 11]
- [6, 7]
- [7, 10]
- [7, 11]
- [8, 9]
- [9, 11]
- [10, 11]
