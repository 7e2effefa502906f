id: syn-3833
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2580
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2580
nodes:
- {id: 0, label: ARM_B, length: 0.11369029275766193, volume: 0.08990495761623427,
  height: 0.6461187214611872}
- {id: 1, label: LEG_B, length: 0.2781170975286179, volume: 0.23503724633958387, height: 0.27579908675799075}
- {id: 2, label: BODY, length: 0.028486467625166382, volume: 0.03056768558951965,
  height: 0.7397260273972603}
- {id: 3, label: LOWBODY, length: 0.06608443543265646, volume: 0.11161058309786798,
  height: 0.6438356164383562}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.10993997814736625, volume: 0.1970202928332905,
  height: 0.8835616438356165}
- {id: 5, label: LEG_A, length: 0.28174149050209035, volume: 0.23221166195735937,
  height: 0.2577054794520548}
- {id: 6, label: ARM_A, length: 0.12194023800644085, volume: 0.10364757256614436,
  height: 0.6583400483481063}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
