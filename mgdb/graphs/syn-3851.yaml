id: syn-3851
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 390
nodes:
- {id: 0, label: LEG_A, length: 0.2582038409057259, volume: 0.2726044060008109, height: 0.3242594910304546}
- {id: 1, label: LEG_B, length: 0.21317138058107202, volume: 0.24435734558724154,
  height: 0.43614202437731847}
- {id: 2, label: LOWBODY, length: 0.05979834873459238, volume: 0.1398837680767671,
  height: 0.7309368191721133}
- {id: 3, label: ARM_B, length: 0.17510962875842678, volume: 0.10825787268549805,
  height: 0.7289915966386552}
- {id: 4, label: BODY, length: 0.015641826326871867, volume: 0.01675902148939046,
  height: 0.7941176470588235}
- {id: 5, label: HEAD, length: 0.08953011361814554, volume: 0.1271793485606163, height: 0.9029411764705881}
- {id: 6, label: ARM_A, length: 0.1885448610751655, volume: 0.09095823759967563, height: 0.796712802768166}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
