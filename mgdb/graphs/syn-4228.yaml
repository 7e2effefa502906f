id: syn-4228
topology: ARM+BODY+BODY_UPARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 810
nodes:
- {id: 0, label: ARM_A, length: 0.13274856446250732, volume: 0.10922146636432352,
  height: 0.638157894736842}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.10683574509424723, volume: 0.19576719576719578,
  height: 0.8815789473684209}
- {id: 2, label: BODY_UPARM, length: 0.07729938272449084, volume: 0.136432350718065,
  height: 0.6969696969696968}
- {id: 3, label: LEG_B, length: 0.27879780386024944, volume: 0.2214663643235072, height: 0.27660818713450286}
- {id: 4, label: BODY, length: 0.03369175366901328, volume: 0.047745023935500126,
  height: 0.5869883040935672}
- {id: 5, label: LEG_A, length: 0.26791921569834687, volume: 0.21844293272864704,
  height: 0.31241565452091763}
- {id: 6, label: LOWARM_A, length: 0.10270753449114499, volume: 0.07092466616276141,
  height: 0.5770285087719298}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
