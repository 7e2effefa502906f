id: syn-4054
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2070
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2070
nodes:
- {id: 0, label: LEG_B, length: 0.2098729752492753, volume: 0.173979787642318, height: 0.20146520146520147}
- {id: 1, label: LEG_A, length: 0.05631157816546848, volume: 0.056415504669310466,
  height: 0.2857142857142857}
- {id: 2, label: ARM_B, length: 0.16096711771407243, volume: 0.0950492516310605, height: 0.7791666666666667}
- {id: 3, label: LOWBODY, length: 0.022602983968188498, volume: 0.037738262760649864,
  height: 0.4}
- {id: 4, label: HEAD, length: 0.07980096659456161, volume: 0.12293718817960853, height: 0.8080357142857143}
- {id: 5, label: BODY, length: 0.0618307556794301, volume: 0.15453498784700012, height: 0.537087912087912}
- {id: 6, label: ARM_A, length: 0.14391002890030113, volume: 0.09274657797108864,
  height: 0.8105867346938775}
- {id: 7, label: LEG_A, length: 0.042041256849162885, volume: 0.09121146219777407,
  height: 0.3816964285714286}
- {id: 8, label: LEG_B, length: 0.04411677176034106, volume: 0.05168223103492387,
  height: 0.4375000000000001}
- {id: 9, label: LEG_A, length: 0.17854556511919847, volume: 0.12370474606626582,
  height: 0.22584033613445378}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
