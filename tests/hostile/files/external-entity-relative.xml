<?xml version="1.0"?>
<!DOCTYPE Transmittal [<!ENTITY secret SYSTEM "../../../../../../etc/hostname">]>
<Transmittal format="sedris-light/1" name="&secret;"/>
