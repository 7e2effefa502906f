id: syn-3972
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4080
nodes:
- {id: 0, label: LEG_B, length: 0.23810563089588993, volume: 0.26611027500342044,
  height: 0.2725161017843945}
- {id: 1, label: ARM_A, length: 0.1539179195891523, volume: 0.08222739088794637, height: 0.8552875695732839}
- {id: 2, label: LOWBODY, length: 0.06598531035041529, volume: 0.14776303187850595,
  height: 0.6103896103896105}
- {id: 3, label: BODY, length: 0.020659776292928186, volume: 0.028458065398823368,
  height: 0.7196969696969696}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.27857640522287086, volume: 0.2275277055684772,
  height: 0.8403569219895748}
- {id: 5, label: LEG_A, length: 0.24275495764874352, volume: 0.24791353126282664,
  height: 0.25860647289218713}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
