id: syn-3849
topology: ARM*2+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 240
nodes:
- {id: 0, label: BODY_LEGS, length: 0.22332526768771566, volume: 0.07626370855918314,
  height: 0.10705882352941176}
- {id: 1, label: LEG_A, length: 0.06809250804855453, volume: 0.04802722803479137,
  height: 0.27511111111111114}
- {id: 2, label: UNLABELED, length: 0.030867020061168177, volume: 0.0076893987142316895,
  height: 0.21999999999999997}
- {id: 3, label: ARM_A, length: 0.15205713922457045, volume: 0.09529812176982225,
  height: 0.6602666666666667}
- {id: 4, label: LEG_B, length: 0.06530450414692719, volume: 0.04033782932055968,
  height: 0.26707070707070707}
- {id: 5, label: BODY_LEGS, length: 0.1984454191581885, volume: 0.4313626622967351,
  height: 0.5597306397306396}
- {id: 6, label: UNLABELED, length: 0.015556846900562579, volume: 0.008319677297365434,
  height: 0.7866666666666666}
- {id: 7, label: HEAD_UPARMS_BODY, length: 0.10188847478435642, volume: 0.18920963065675026,
  height: 0.8999999999999999}
- {id: 8, label: ARM_B, length: 0.14446281998795654, volume: 0.10349174335056092,
  height: 0.730909090909091}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
