id: syn-4229
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 840
nodes:
- {id: 0, label: ARM_B, length: 0.17123324683639818, volume: 0.10122501611863313,
  height: 0.6593103448275862}
- {id: 1, label: BODY, length: 0.027116379319274575, volume: 0.03713733075435203,
  height: 0.7457777777777777}
- {id: 2, label: LEG_B, length: 0.27065827874895443, volume: 0.23004513217279174,
  height: 0.28088888888888885}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.09638885446094758, volume: 0.1975499677627337,
  height: 0.8866666666666667}
- {id: 4, label: LOWBODY, length: 0.06927617436468851, volume: 0.1272727272727273,
  height: 0.6408080808080808}
- {id: 5, label: LEG_A, length: 0.26075331561671883, volume: 0.2263056092843327, height: 0.31142857142857144}
- {id: 6, label: ARM_A, length: 0.10457375065301808, volume: 0.0804642166344294, height: 0.6256209150326797}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
