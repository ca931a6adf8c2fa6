<?xml version="1.0"?>
<!DOCTYPE Transmittal SYSTEM "file:///etc/passwd">
<Transmittal format="sedris-light/1"/>
