id: syn-3986
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4350
nodes:
- {id: 0, label: ARM_A, length: 0.161658547975102, volume: 0.10164310278945358, height: 0.6658227848101266}
- {id: 1, label: BODY_LEGS, length: 0.1399411900686237, volume: 0.3521844351038085,
  height: 0.6012658227848101}
- {id: 2, label: BODY, length: 0.03333847183454583, volume: 0.046873009807667815,
  height: 0.7911392405063291}
- {id: 3, label: LEG_A, length: 0.2336434458244772, volume: 0.1515730480193606, height: 0.19450447669033652}
- {id: 4, label: LEG_B, length: 0.20685334452712176, volume: 0.1473697618137817, height: 0.22820976491862568}
- {id: 5, label: HEAD, length: 0.09243893643229045, volume: 0.11998471532288882, height: 0.9113924050632911}
- {id: 6, label: ARM_B, length: 0.13212606333783916, volume: 0.08037192714303912,
  height: 0.7414104882459311}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
