id: syn-4218
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 300
nodes:
- {id: 0, label: UNLABELED, length: 0.045637926608968996, volume: 0.009423434593924366,
  height: 0.6678082191780823}
- {id: 1, label: ARM_A, length: 0.11188107677597854, volume: 0.09597024178549288,
  height: 0.7585616438356164}
- {id: 2, label: LOWBODY, length: 0.05108133316300708, volume: 0.027030378177309362,
  height: 0.7020547945205479}
- {id: 3, label: LEG_A, length: 0.16723741383491195, volume: 0.1148171109733416, height: 0.18493150684931509}
- {id: 4, label: ARM_B, length: 0.16215110242210676, volume: 0.11419714817110974,
  height: 0.7787924911212581}
- {id: 5, label: LEG_B, length: 0.18670652472078622, volume: 0.11432114073155611,
  height: 0.17305936073059355}
- {id: 6, label: BODY_LEGS, length: 0.17569952600169403, volume: 0.38177309361438316,
  height: 0.5547945205479452}
- {id: 7, label: BODY, length: 0.02096231869927353, volume: 0.018598884066955982,
  height: 0.7636986301369861}
- {id: 8, label: HEAD, length: 0.07864277777327287, volume: 0.12386856788592684, height: 0.9031963470319633}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 7]
- [1, 8]
- [2, 6]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [6, 7]
- [7, 8]
