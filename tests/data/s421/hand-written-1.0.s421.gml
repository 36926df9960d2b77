<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by hand in the layout of IHO S-421 edition 1.0.0 (GML, schema build 1.0.0-20200701)
     and of CIRM's IEC 63173-1 test data: features in <member>, information types in <imember>,
     linked by xlink:href. The waypoints are listed out of order in the file; the RouteWaypoints
     collection gives the order. An action point, extensions and a manual schedule besides the
     calculated one are there to be skipped or not preferred. Not for navigation. -->
<S421:DataSet gml:id="S421.DQSD.TEST.00001"
    xmlns:S421="http://www.iho.int/S421/gml/1.0" xmlns:gml="http://www.opengis.net/gml/3.2"
    xmlns:S100="http://www.iho.int/s100gml/1.0" xmlns:xlink="http://www.w3.org/1999/xlink"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <gml:boundedBy>
    <gml:Envelope srsName="EPSG:4326">
      <gml:lowerCorner>1.2000 103.8000</gml:lowerCorner>
      <gml:upperCorner>1.3000 103.8100</gml:upperCorner>
    </gml:Envelope>
  </gml:boundedBy>
  <member>
    <S421:route gml:id="R1">
      <routeFormatVersion>1.0</routeFormatVersion>
      <routeID>Singapore.Strait.test</routeID>
      <routeEditionNo>3</routeEditionNo>
      <routeInfo xlink:href="#R1.INFO" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeInfo"/>
      <routeWaypoints xlink:href="#R1.WPTS" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypoints"/>
      <routeSchedules xlink:href="#R1.SCHEDS" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeSchedules"/>
      <routeActionPoints xlink:href="#R1.APTS" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeActionPoints"/>
      <routeExtensions gml:id="R1.EXT.1" routeExtensionsManufacturerId="dqsd-tests" routeExtensionsName="note" routeExtensionsVersion="1.0">
        <routeExtensionsNote>skipped by readers that do not know it</routeExtensionsNote>
      </routeExtensions>
    </S421:route>
  </member>
  <imember>
    <S421:routeInfo gml:id="R1.INFO">
      <routeInfoName>Singapore.Strait.test</routeInfoName>
      <routeInfoAuthor>dqsd tests</routeInfoAuthor>
      <routeInfoStatus>2</routeInfoStatus>
      <routeInfoVesselName>TEST VESSEL</routeInfoVesselName>
      <routeInfoVesselMMSI>563000100</routeInfoVesselMMSI>
    </S421:routeInfo>
  </imember>
  <member>
    <S421:routeWaypoints gml:id="R1.WPTS">
      <routeWaypointsCollection xlink:href="#R1" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypointsCollection"/>
      <routeWaypoint xlink:href="#R1.WPT.10" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/consistsOfRouteWaypoint"/>
      <routeWaypoint xlink:href="#R1.WPT.11" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/consistsOfRouteWaypoint"/>
      <routeWaypoint xlink:href="#R1.WPT.12" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/consistsOfRouteWaypoint"/>
    </S421:routeWaypoints>
  </member>
  <member>
    <S421:routeWaypoint gml:id="R1.WPT.12">
      <geometry>
        <S100:pointProperty>
          <S100:Point gml:id="R1.WPT.12.PT" srsName="EPSG:4326">
            <gml:pos>1.300000 103.805000</gml:pos>
          </S100:Point>
        </S100:pointProperty>
      </geometry>
      <routeWaypointID>12</routeWaypointID>
      <routeWaypointName>End</routeWaypointName>
      <routeWaypointFixed>false</routeWaypointFixed>
      <routeWaypointTurnRadius>0.5</routeWaypointTurnRadius>
      <routeWaypointCollection xlink:href="#R1.WPTS" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypointCollection"/>
      <routeWaypointLeg xlink:href="#R1.LEG.12" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypointLeg"/>
    </S421:routeWaypoint>
  </member>
  <member>
    <S421:routeWaypoint gml:id="R1.WPT.10">
      <geometry>
        <S100:pointProperty>
          <S100:Point gml:id="R1.WPT.10.PT" srsName="EPSG:4326">
            <gml:pos>1.200000 103.800000</gml:pos>
          </S100:Point>
        </S100:pointProperty>
      </geometry>
      <routeWaypointID>10</routeWaypointID>
      <routeWaypointName>Start</routeWaypointName>
      <routeWaypointFixed>true</routeWaypointFixed>
      <routeWaypointTurnRadius>0.5</routeWaypointTurnRadius>
      <routeWaypointCollection xlink:href="#R1.WPTS" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypointCollection"/>
    </S421:routeWaypoint>
  </member>
  <member>
    <S421:routeWaypoint gml:id="R1.WPT.11">
      <geometry>
        <S100:pointProperty>
          <S100:Point gml:id="R1.WPT.11.PT" srsName="EPSG:4326">
            <gml:pos>1.250000 103.810000</gml:pos>
          </S100:Point>
        </S100:pointProperty>
      </geometry>
      <routeWaypointID>11</routeWaypointID>
      <routeWaypointName>Turn</routeWaypointName>
      <routeWaypointTurnRadius>0.8</routeWaypointTurnRadius>
      <routeWaypointCollection xlink:href="#R1.WPTS" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypointCollection"/>
      <routeWaypointLeg xlink:href="#R1.LEG.11" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypointLeg"/>
      <routeWaypointExtensions gml:id="R1.WPT.11.EXT.1" routeExtensionsManufacturerId="dqsd-tests" routeExtensionsName="berth" routeExtensionsVersion="1.0"/>
    </S421:routeWaypoint>
  </member>
  <member>
    <S421:routeWaypointLeg gml:id="R1.LEG.11">
      <routeWaypointLegStarboardXTDL>550.0</routeWaypointLegStarboardXTDL>
      <routeWaypointLegPortXTDL>460.0</routeWaypointLegPortXTDL>
      <routeWaypointLegStarboardCL>700.0</routeWaypointLegStarboardCL>
      <routeWaypointLegPortCL>600.0</routeWaypointLegPortCL>
      <routeWaypointLegSafetyContour>15.0</routeWaypointLegSafetyContour>
      <routeWaypointLegSafetyDepth>12.5</routeWaypointLegSafetyDepth>
      <routeWaypointLegGeometryType>1</routeWaypointLegGeometryType>
      <routeWaypointLegSOGMin>10.0</routeWaypointLegSOGMin>
      <routeWaypointLegSOGMax>12.0</routeWaypointLegSOGMax>
      <routeWaypointLegDraft>8.5</routeWaypointLegDraft>
      <routeWaypointLegNote>hand-written</routeWaypointLegNote>
      <routeWaypointLegCollection xlink:href="#R1.WPT.11" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypointLegCollection"/>
    </S421:routeWaypointLeg>
  </member>
  <member>
    <S421:routeWaypointLeg gml:id="R1.LEG.12">
      <routeWaypointLegGeometryType>2</routeWaypointLegGeometryType>
      <routeWaypointLegCollection xlink:href="#R1.WPT.12" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeWaypointLegCollection"/>
    </S421:routeWaypointLeg>
  </member>
  <member>
    <S421:routeActionPoints gml:id="R1.APTS">
      <routeActionPointsCollection xlink:href="#R1" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeActionPointsCollection"/>
    </S421:routeActionPoints>
  </member>
  <imember>
    <S421:routeSchedules gml:id="R1.SCHEDS">
      <routeSchedule xlink:href="#R1.SCHED.1" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeSchedule"/>
    </S421:routeSchedules>
  </imember>
  <imember>
    <S421:routeSchedule gml:id="R1.SCHED.1">
      <routeScheduleID>1</routeScheduleID>
      <routeScheduleName>Passage</routeScheduleName>
      <routeScheduleCollection xlink:href="#R1.SCHEDS" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleCollection"/>
      <routeScheduleManual xlink:href="#R1.SCHED.1.MAN" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleManual"/>
      <routeScheduleCalculated xlink:href="#R1.SCHED.1.CAL" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleCalculated"/>
    </S421:routeSchedule>
  </imember>
  <imember>
    <S421:routeScheduleManual gml:id="R1.SCHED.1.MAN">
      <routeScheduleCollection xlink:href="#R1.SCHED.1" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleCollection"/>
      <routeScheduleElement xlink:href="#R1.SCHED.1.MAN.1" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleElement"/>
    </S421:routeScheduleManual>
  </imember>
  <imember>
    <S421:routeScheduleElement gml:id="R1.SCHED.1.MAN.1">
      <routeWaypointId>10</routeWaypointId>
      <routeScheduleElementPlanSOG>9.0</routeScheduleElementPlanSOG>
      <routeScheduleElementETD>2026-12-15T07:00:00Z</routeScheduleElementETD>
      <routeScheduleElementManualCollection xlink:href="#R1.SCHED.1.MAN" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleElementManualCollection"/>
    </S421:routeScheduleElement>
  </imember>
  <imember>
    <S421:routeScheduleCalculated gml:id="R1.SCHED.1.CAL">
      <routeScheduleCollection xlink:href="#R1.SCHED.1" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleCollection"/>
      <routeScheduleElement xlink:href="#R1.SCHED.1.CAL.1" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleElement"/>
      <routeScheduleElement xlink:href="#R1.SCHED.1.CAL.2" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleElement"/>
      <routeScheduleElement xlink:href="#R1.SCHED.1.CAL.3" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleElement"/>
    </S421:routeScheduleCalculated>
  </imember>
  <imember>
    <S421:routeScheduleElement gml:id="R1.SCHED.1.CAL.1">
      <routeWaypointId>10</routeWaypointId>
      <routeScheduleElementPlanSOG>12.0</routeScheduleElementPlanSOG>
      <routeScheduleElementETD>2026-12-15T08:00:00Z</routeScheduleElementETD>
      <routeScheduleElementCalculatedCollection xlink:href="#R1.SCHED.1.CAL" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleElementCalculatedCollection"/>
    </S421:routeScheduleElement>
  </imember>
  <imember>
    <S421:routeScheduleElement gml:id="R1.SCHED.1.CAL.2">
      <routeWaypointId>11</routeWaypointId>
      <routeScheduleElementPlanSOG>12.0</routeScheduleElementPlanSOG>
      <routeScheduleElementETA>2026-12-15T08:28:00Z</routeScheduleElementETA>
      <routeScheduleElementETAWindowBefore>10</routeScheduleElementETAWindowBefore>
      <routeScheduleElementCalculatedCollection xlink:href="#R1.SCHED.1.CAL" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleElementCalculatedCollection"/>
    </S421:routeScheduleElement>
  </imember>
  <imember>
    <S421:routeScheduleElement gml:id="R1.SCHED.1.CAL.3">
      <routeWaypointId>12</routeWaypointId>
      <routeScheduleElementETA>2026-12-15T08:56:00</routeScheduleElementETA>
      <routeScheduleElementCalculatedCollection xlink:href="#R1.SCHED.1.CAL" xlink:arcrole="http://www.iho.int/S-421/gml/1.0/roles/routeScheduleElementCalculatedCollection"/>
    </S421:routeScheduleElement>
  </imember>
</S421:DataSet>
