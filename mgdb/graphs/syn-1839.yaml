id: syn-1839
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.022579481212076816, volume: 0.0011190898069570084,
  height: 0.8655737704918033}
- {id: 1, label: ARM_B, length: 0.16113100726552657, volume: 0.09512263359134569,
  height: 0.8251366120218581}
- {id: 2, label: UNLABELED, length: 0.018176509608206895, volume: 0.0011190898069570084,
  height: 0.8819672131147541}
- {id: 3, label: LEG_B, length: 0.20441007276581855, volume: 0.26354564953837545,
  height: 0.25229908036785287}
- {id: 4, label: LOWBODY, length: 0.057890208712498746, volume: 0.046162454536976594,
  height: 0.5281030444964872}
- {id: 5, label: UNLABELED, length: 0.01086440845623017, volume: 0.0029842394852186887,
  height: 0.4918032786885246}
- {id: 6, label: BODY, length: 0.052432757731039496, volume: 0.1256178308309242, height: 0.6078184110970996}
- {id: 7, label: HEAD, length: 0.07484585828008504, volume: 0.11713139979483353, height: 0.8678881388621025}
- {id: 8, label: LEG_A, length: 0.2010363337861938, volume: 0.2517952065653269, height: 0.24668227946916474}
- {id: 9, label: ARM_A, length: 0.16150120300653067, volume: 0.09363051384873636,
  height: 0.8251366120218578}
- {id: 10, label: UNLABELED, length: 0.018176509608206895, volume: 0.0011190898069570084,
  height: 0.8819672131147541}
- {id: 11, label: UNLABELED, length: 0.016955649567586325, volume: 0.0006528023873915882,
  height: 0.8688524590163935}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [1, 9]
- [3, 5]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
- [9, 10]
- [9, 11]
- [10, 11]
