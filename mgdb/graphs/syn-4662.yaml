id: syn-4662
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 825
nodes:
- {id: 0, label: ARM_A, length: 0.12597205543871334, volume: 0.09101602705484486,
  height: 0.6489283074648929}
- {id: 1, label: LOWBODY, length: 0.044028858898713476, volume: 0.0512424643434789,
  height: 0.6531165311653117}
- {id: 2, label: BODY, length: 0.049567460420512854, volume: 0.05852080576385826,
  height: 0.6960252935862692}
- {id: 3, label: LEG_B, length: 0.25860099627116784, volume: 0.2179826496103514, height: 0.27515243902439024}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.11593198669447287, volume: 0.22952506984267018,
  height: 0.8778552071235}
- {id: 5, label: LOWBODY, length: 0.03250369249547167, volume: 0.022790766063814145,
  height: 0.6158536585365854}
- {id: 6, label: UNLABELED, length: 0.012606645621538442, volume: 0.009925011027790032,
  height: 0.573170731707317}
- {id: 7, label: LEG_A, length: 0.2717619102471797, volume: 0.22562858403176003, height: 0.3029810298102981}
- {id: 8, label: LOWARM_A, length: 0.08902639391222987, volume: 0.09336862226143214,
  height: 0.5844947735191637}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
