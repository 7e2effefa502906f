id: syn-4596
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 105
nodes:
- {id: 0, label: UNLABELED, length: 0.028111288984823523, volume: 0.0033161385408990423,
  height: 0.7262382864792504}
- {id: 1, label: UNLABELED, length: 0.016894292841299223, volume: 0.001105379513633014,
  height: 0.7429718875502008}
- {id: 2, label: ARM_B, length: 0.11231417237518819, volume: 0.08555637435519528,
  height: 0.7570281124497992}
- {id: 3, label: HEAD_UPARM, length: 0.08141669248366012, volume: 0.1361090641120118,
  height: 0.9093875502008033}
- {id: 4, label: LEG_B, length: 0.15811504465116083, volume: 0.10464259395725867,
  height: 0.16619418851878104}
- {id: 5, label: BODY_LEGS, length: 0.14589558648212322, volume: 0.3749447310243183,
  height: 0.5421686746987951}
- {id: 6, label: LOWBODY, length: 0.03637466309493019, volume: 0.035151068533529846,
  height: 0.7660642570281125}
- {id: 7, label: BODY, length: 0.0572844165558967, volume: 0.023581429624170966, height: 0.8249665327978581}
- {id: 8, label: LOWBODY, length: 0.0495605083998361, volume: 0.036477523949889464,
  height: 0.674698795180723}
- {id: 9, label: LEG_A, length: 0.16698598408929627, volume: 0.10663227708179808,
  height: 0.15629183400267738}
- {id: 10, label: ARM_A, length: 0.14704735004178565, volume: 0.0924834193072955,
  height: 0.7757697456492638}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [2, 7]
- [2, 10]
- [3, 6]
- [3, 7]
- [3, 10]
- [4, 5]
- [4, 9]
- [5, 6]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 8]
- [6, 10]
- [7, 10]
