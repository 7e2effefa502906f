id: syn-3867
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 870
nodes:
- {id: 0, label: LEG_B, length: 0.2415984305064788, volume: 0.24783969943644335, height: 0.3319490586932447}
- {id: 1, label: LEG_A, length: 0.23814067369940065, volume: 0.22366938008766438,
  height: 0.31519274376417233}
- {id: 2, label: LOWBODY, length: 0.07025721301819551, volume: 0.17144646211646838,
  height: 0.7635281385281386}
- {id: 3, label: ARM_B, length: 0.15134931675119456, volume: 0.10381966186599875,
  height: 0.7383241758241759}
- {id: 4, label: BODY, length: 0.01441942578493244, volume: 0.016405760801502817,
  height: 0.8273809523809524}
- {id: 5, label: HEAD, length: 0.10696008754000193, volume: 0.14364433312460867, height: 0.9216269841269842}
- {id: 6, label: ARM_A, length: 0.1772748526997962, volume: 0.09317470256731372, height: 0.6916666666666665}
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
