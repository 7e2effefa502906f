id: syn-3453
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.01317065556308345, volume: 0.0004306367271608736,
  height: 0.8945783132530122}
- {id: 1, label: ARM_B, length: 0.16972390230736076, volume: 0.09492463857274686,
  height: 0.8711512717536815}
- {id: 2, label: UNLABELED, length: 0.012048986781644788, volume: 0.0003691171947093202,
  height: 0.9036144578313253}
- {id: 3, label: LEG_B, length: 0.22467691364516723, volume: 0.2740079975392187, height: 0.2725517454433117}
- {id: 4, label: BODY, length: 0.058077333387945906, volume: 0.03771147339280222,
  height: 0.7783132530120482}
- {id: 5, label: LOWBODY, length: 0.06274932994993222, volume: 0.13866502614580128,
  height: 0.6749665327978581}
- {id: 6, label: HEAD, length: 0.07845776823304892, volume: 0.12279298677330053, height: 0.8909321496512366}
- {id: 7, label: ARM_A, length: 0.17196723987023813, volume: 0.09726238080590588,
  height: 0.8711512717536815}
- {id: 8, label: LEG_A, length: 0.18390822791685024, volume: 0.23309750845893573,
  height: 0.4573532224134633}
- {id: 9, label: UNLABELED, length: 0.012048986781644788, volume: 0.00024607812980621346,
  height: 0.9036144578313253}
- {id: 10, label: UNLABELED, length: 0.01317065556308345, volume: 0.0004921562596124269,
  height: 0.8945783132530122}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 7]
- [3, 5]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 9]
- [7, 10]
- [9, 10]
