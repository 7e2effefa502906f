id: syn-4122
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_A, length: 0.12129059087348715, volume: 0.07720084671896402,
  height: 0.8302068302068302}
- {id: 1, label: LOWARM_B, length: 0.038045270097800364, volume: 0.022786701531565184,
  height: 0.6607744107744109}
- {id: 2, label: LOWARM_A, length: 0.07528209407922778, volume: 0.05030506786203461,
  height: 0.6799242424242424}
- {id: 3, label: LOWBODY, length: 0.04392387149157129, volume: 0.03835138837006599,
  height: 0.7417027417027419}
- {id: 4, label: LOWBODY, length: 0.02448821759340234, volume: 0.03548748599178184,
  height: 0.6212121212121213}
- {id: 5, label: HEAD, length: 0.06518039118489463, volume: 0.12401942472917445, height: 0.9166666666666667}
- {id: 6, label: BODY, length: 0.02556264302415327, volume: 0.019549246669157014,
  height: 0.8015151515151515}
- {id: 7, label: ARM_B, length: 0.048497533285606374, volume: 0.07520856680363591,
  height: 0.7365319865319867}
- {id: 8, label: LOWBODY, length: 0.04641478756657527, volume: 0.07720084671896402,
  height: 0.6818181818181819}
- {id: 9, label: UNLABELED, length: 0.01411393726382227, volume: 0.006474909724816336,
  height: 0.7550505050505051}
- {id: 10, label: UNLABELED, length: 0.013517688503061872, volume: 0.009338812103100485,
  height: 0.6060606060606062}
- {id: 11, label: LEG_A, length: 0.2358652918577487, volume: 0.22375793799028762,
  height: 0.2755461592670896}
- {id: 12, label: LEG_B, length: 0.24781768317864875, volume: 0.24031876478645248,
  height: 0.2827134986225895}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [2, 9]
- [3, 8]
- [3, 9]
- [4, 8]
- [4, 10]
- [5, 6]
- [6, 7]
- [6, 9]
- [7, 9]
- [8, 9]
- [8, 10]
- [10, 11]
- [10, 12]
- [11, 12]
