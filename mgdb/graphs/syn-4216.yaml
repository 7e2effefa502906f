id: syn-4216
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 450
nodes:
- {id: 0, label: ARM_A, length: 0.16663441072003254, volume: 0.08697972251867664,
  height: 0.8913502109704641}
- {id: 1, label: UNLABELED, length: 0.024498984221455782, volume: 0.0013340448239060835,
  height: 0.9915611814345991}
- {id: 2, label: BODY, length: 0.015178417175863145, volume: 0.016008537886873, height: 0.7960618846694795}
- {id: 3, label: HEAD, length: 0.0858826346481982, volume: 0.11606189967982924, height: 0.9050632911392404}
- {id: 4, label: LOWBODY, length: 0.08150182493550151, volume: 0.20530949839914622,
  height: 0.6777426160337552}
- {id: 5, label: LEG_A, length: 0.24220629412021566, volume: 0.24559765208110995,
  height: 0.29113924050632906}
- {id: 6, label: ARM_B, length: 0.16280647194905978, volume: 0.09418356456776948,
  height: 0.8142053445850914}
- {id: 7, label: LEG_B, length: 0.22129096222967345, volume: 0.23452508004268943,
  height: 0.48734177215189867}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
