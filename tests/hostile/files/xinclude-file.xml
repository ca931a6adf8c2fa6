<?xml version="1.0"?>
<Transmittal format="sedris-light/1" xmlns:xi="http://www.w3.org/2001/XInclude">
  <xi:include href="file:///etc/passwd" parse="text"/>
</Transmittal>
