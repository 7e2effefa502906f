id: syn-3768
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_B, length: 0.13506880697470544, volume: 0.10031347962382445,
  height: 0.6929955290611026}
- {id: 1, label: LEG_B, length: 0.2656899262511271, volume: 0.25679205851619646, height: 0.2881147540983607}
- {id: 2, label: HEAD, length: 0.08940419005412434, volume: 0.12944096133751307, height: 0.8934426229508196}
- {id: 3, label: BODY, length: 0.026592199470407463, volume: 0.02168234064785789,
  height: 0.7595628415300546}
- {id: 4, label: LOWBODY, length: 0.057306752107015364, volume: 0.1333594566353187,
  height: 0.6646174863387978}
- {id: 5, label: LEG_A, length: 0.2719544145188381, volume: 0.24712643678160917, height: 0.27439500390320065}
- {id: 6, label: ARM_A, length: 0.15398371062378205, volume: 0.11128526645768025,
  height: 0.6887522768670309}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
