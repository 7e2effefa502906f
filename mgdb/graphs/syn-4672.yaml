id: syn-4672
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_B, length: 0.19315752345670534, volume: 0.11027346637102736,
  height: 0.6189632255206025}
- {id: 1, label: LEG_B, length: 0.2209020941132448, volume: 0.188839615668884, height: 0.3442622950819672}
- {id: 2, label: BODY, length: 0.02498996337401285, volume: 0.037028824833702886,
  height: 0.901639344262295}
- {id: 3, label: LOWBODY, length: 0.11562162387171686, volume: 0.29438285291943833,
  height: 0.8107302533532044}
- {id: 4, label: LEG_A, length: 0.21299251841262126, volume: 0.18832224685883225,
  height: 0.3386736214605067}
- {id: 5, label: HEAD, length: 0.06722045121426264, volume: 0.11278640059127866, height: 0.9371584699453552}
- {id: 6, label: ARM_A, length: 0.1651158255574364, volume: 0.06836659275683667, height: 0.8037909836065573}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
