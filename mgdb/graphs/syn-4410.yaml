id: syn-4410
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2190
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2190
nodes:
- {id: 0, label: LEG_A, length: 0.25983068303357715, volume: 0.23862878484727224,
  height: 0.2930041152263373}
- {id: 1, label: LOWBODY, length: 0.08123581626639054, volume: 0.19221021742030145,
  height: 0.707716049382716}
- {id: 2, label: LEG_B, length: 0.24272197185686079, volume: 0.2526343870881686, height: 0.29238683127572}
- {id: 3, label: ARM_A, length: 0.17144978228096355, volume: 0.08843537414965986,
  height: 0.8904320987654323}
- {id: 4, label: BODY, length: 0.01568027314435089, volume: 0.022942510337468323,
  height: 0.8194444444444444}
- {id: 5, label: HEAD, length: 0.07751348080737275, volume: 0.11884753901560625, height: 0.9166666666666667}
- {id: 6, label: ARM_B, length: 0.15156799261048434, volume: 0.08630118714152328,
  height: 0.7381687242798355}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
