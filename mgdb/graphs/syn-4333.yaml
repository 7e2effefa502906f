id: syn-4333
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1020
nodes:
- {id: 0, label: LOWARM_A, length: 0.13466985409377807, volume: 0.08185430463576158,
  height: 0.6246087636932708}
- {id: 1, label: LEG_A, length: 0.21152096379149557, volume: 0.1633112582781457, height: 0.24509449861562538}
- {id: 2, label: LOWBODY, length: 0.034564946207852304, volume: 0.04543046357615894,
  height: 0.5555555555555555}
- {id: 3, label: LOWBODY, length: 0.0336357338755843, volume: 0.025298013245033113,
  height: 0.733274647887324}
- {id: 4, label: ARM_A, length: 0.0446169346594297, volume: 0.05456953642384106, height: 0.7649647887323945}
- {id: 5, label: LOWBODY, length: 0.038471122564137566, volume: 0.06980132450331127,
  height: 0.6351441985244802}
- {id: 6, label: LOWBODY, length: 0.028959734682719257, volume: 0.022913907284768213,
  height: 0.7103286384976526}
- {id: 7, label: LEG_B, length: 0.2524721489840716, volume: 0.2376158940397351, height: 0.2774035517452541}
- {id: 8, label: BODY, length: 0.01489066370561806, volume: 0.01033112582781457, height: 0.7488262910798124}
- {id: 9, label: HEAD_BODY_UPARMS, length: 0.1038990176658099, volume: 0.19165562913907283,
  height: 0.8802816901408452}
- {id: 10, label: ARM_B, length: 0.10229887976950365, volume: 0.09721854304635762,
  height: 0.6909693454846728}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
