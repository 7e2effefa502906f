id: syn-1479
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_C, length: 0.3151900318161893, volume: 0.1999488294742228, height: 0.8049464558898523}
- {id: 1, label: LEG_B, length: 0.22021745894359548, volume: 0.21721888192401173,
  height: 0.27634611355541583}
- {id: 2, label: LOWBODY, length: 0.051884303024072334, volume: 0.13560189330945374,
  height: 0.6343161343161343}
- {id: 3, label: LOWBODY, length: 0.046017241300467276, volume: 0.03083024178073429,
  height: 0.6905405405405406}
- {id: 4, label: BODY, length: 0.02493918856741968, volume: 0.019700652424203654,
  height: 0.8648648648648649}
- {id: 5, label: LOWBODY, length: 0.03706166437140073, volume: 0.05974158884482537,
  height: 0.751689189189189}
- {id: 6, label: UNLABELED, length: 0.0187138469699201, volume: 0.007675578866572852,
  height: 0.8412162162162161}
- {id: 7, label: HEAD, length: 0.04673038934863543, volume: 0.0983753358065754, height: 0.9324324324324323}
- {id: 8, label: LEG_A, length: 0.2392458756582996, volume: 0.2309069975694, height: 0.2608778991757714}
edges:
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 8]
- [2, 3]
- [2, 5]
- [2, 8]
- [3, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
