id: syn-3796
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1380
nodes:
- {id: 0, label: LOWARM_A, length: 0.10422359436963194, volume: 0.059909570459683495,
  height: 0.659018987341772}
- {id: 1, label: ARM_A, length: 0.04710804345639364, volume: 0.07573474001507159,
  height: 0.8069620253164556}
- {id: 2, label: BODY_LEGS, length: 0.1530438909954102, volume: 0.36297412710374277,
  height: 0.5569620253164557}
- {id: 3, label: BODY, length: 0.026641245239337967, volume: 0.015950766139161014,
  height: 0.7493670886075948}
- {id: 4, label: HEAD_UPARM, length: 0.1034555895632299, volume: 0.1493343381060035,
  height: 0.8979895755770663}
- {id: 5, label: LEG_A, length: 0.20580469496767764, volume: 0.12195428284350665,
  height: 0.17440225035161738}
- {id: 6, label: ARM_B, length: 0.15079930493094487, volume: 0.09859331826174327,
  height: 0.678591084204733}
- {id: 7, label: LEG_B, length: 0.20892363647737383, volume: 0.11554885707108765,
  height: 0.17440225035161738}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 7]
