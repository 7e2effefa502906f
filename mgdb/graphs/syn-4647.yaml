id: syn-4647
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2085
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2085
nodes:
- {id: 0, label: UNLABELED, length: 0.017095857437734525, volume: 0.0007732321102207226,
  height: 0.9318181818181819}
- {id: 1, label: ARM_B, length: 0.17273591003206668, volume: 0.10621397441304654,
  height: 0.7208853238265005}
- {id: 2, label: UNLABELED, length: 0.018100318211878248, volume: 0.000632644453816955,
  height: 0.9393939393939394}
- {id: 3, label: LEG_B, length: 0.17444086121073607, volume: 0.1294812315478701, height: 0.14037433155080217}
- {id: 4, label: BODY_LEGS, length: 0.1343728847854636, volume: 0.3952621959791931,
  height: 0.36750841750841756}
- {id: 5, label: LEG_A, length: 0.040323365618503776, volume: 0.06213974413046535,
  height: 0.2897727272727273}
- {id: 6, label: BODY, length: 0.016002255427891833, volume: 0.01933080275551807,
  height: 0.5925925925925928}
- {id: 7, label: HEAD, length: 0.0721595047867671, volume: 0.11387600168705189, height: 0.7259259259259261}
- {id: 8, label: ARM_A, length: 0.1677163388046851, volume: 0.08477435681147197, height: 0.7868389780154487}
- {id: 9, label: LEG_B, length: 0.043885048986101655, volume: 0.01412905946857866,
  height: 0.3242424242424243}
- {id: 10, label: LEG_A, length: 0.14316765469817141, volume: 0.07338675664276678,
  height: 0.15726227795193315}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 9]
- [5, 10]
- [6, 7]
- [6, 8]
- [7, 8]
- [9, 10]
